"""Optional compiled kernels (numba) for the batched solves, built from the generated modules."""
