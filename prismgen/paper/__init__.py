"""The paper's robot: its published tables and the solver of its own CE1-CE6 formulation."""
