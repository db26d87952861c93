"""Equilibrium from generated modules: Newton (scalar and batched), stability, the balance
certificate, clearance, IK, motion, calibration and results.
"""
