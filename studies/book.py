"""The monograph's reference numbers (studies/book_values.json): one place for every value a
study page compares with, each with its table, figure and section."""
import json
import os

BOOK_VALUES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "book_values.json")


def values(path=BOOK_VALUES):
    """{key: entry} of the book values file; entry["value"] is a number or a dict of numbers."""
    with open(path) as f:
        return json.load(f)["values"]


def table_3_1(path=BOOK_VALUES):
    """Table 3.1 as {rate: (mean, std, max, min)} of sigma_m/E0 [1e-3]; rates as the book prints them ("1", "10", "1e3", ...)."""
    out = {}
    for k, v in values(path).items():
        if k.startswith("table_3_1."):
            x = v["value"]
            out[v["strain_rate_per_s"]] = (x["mean"], x["std"], x["max"], x["min"])
    return out


def tables_4_1_4_2(path=BOOK_VALUES):
    """Tables 4.1 (a/C_L = 0.135) and 4.2 (0.08) as {rate: {row: (v/C_L, sigma_r/K0, rho/rho0), "xD": x, "xC_x": x}}."""
    out = {}
    for k, v in values(path).items():
        if k.startswith("table_4_1.") or k.startswith("table_4_2."):
            row = k.split(".", 1)[1]
            x = v["value"]
            out.setdefault(v["rate_over_CL"], {})[row] = (
                (x["v_over_CL"], x["sigma_r_over_K0"], x["rho_over_rho0"]) if isinstance(x, dict) else x)
    return out
