"""studies.book: the book values file holds what the pages compare with."""
import unittest

from studies import book


class BookValues(unittest.TestCase):
    def test_every_value_names_its_source(self):
        for key, v in book.values().items():
            for field in ("value", "table", "figure", "section", "page"):
                self.assertIn(field, v, key)
            self.assertTrue(v["table"] or v["figure"], key)

    def test_table_3_1(self):
        t = book.table_3_1()
        self.assertEqual(sorted(t), ["1", "10", "1e3", "1e5", "1e7"])
        self.assertEqual(t["1e5"], (0.482, 0.00209, 0.487, 0.478))  # mean, std, max, min as printed

    def test_tables_4_1_4_2(self):
        t = book.tables_4_1_4_2()
        self.assertEqual(t["0.135"]["cavity"], (0.135, 0.109, 1.106))
        self.assertEqual(t["0.08"]["xD"], 0.68)


if __name__ == "__main__":
    unittest.main()
