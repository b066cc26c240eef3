"""Observers of a run: trace files (``trace``), metrics (``metrics``), Rerun recordings
(``record``, the only importer of rerun), and the run directory's manifest (``rundir``)."""
