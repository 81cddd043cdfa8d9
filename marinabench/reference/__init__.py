"""Numpy references of the numba fast paths -- test oracles only; no production module imports
this package.

* :mod:`marinabench.reference.tracker` -- the particle filter (prediction, updates, resampling,
  bootstrap, a whole step) with explicit noise arrays;
* :mod:`marinabench.reference.sensors` -- camera and LiDAR coverage and detection probability,
  derived independently of the kernels' arithmetic.
"""
