"""The paper's reference case: the report, its text and the diagnosis of Table 2."""
