"""oitbench history: results across revisions (reports/history.py)."""
