"""From a topology to generated NumPy code: the sympy derivation, the formulations, the printer,
the module spec and the module cache.
"""
