"""The commands' work: one run and many over a process pool or Dask (``run``), ``cosim
check`` (``check``), ``cosim experiments`` (``experiments``), ``cosim sweep`` (``sweep``) and
its report (``sweep_report``), ``cosim import`` (``importer``) and ``cosim plot`` (``figures``)."""
