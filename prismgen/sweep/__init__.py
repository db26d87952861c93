"""Design sweeps: grids of family members form-found, generated, solved and mapped, locally or on
Dask.
"""
