"""The analysis of the study scripts scripts/results-*: fits, statistics and page generation, as tested functions."""
