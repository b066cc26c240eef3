"""The commands' work: one run (``run``), many runs over a process pool or Dask
(``batch``), ``cosim check``, ``cosim experiments``, ``cosim sweep`` and its report."""
