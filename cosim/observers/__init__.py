"""Observers of a run: the trace files and the run directory's manifest (``trace``), metrics
(``metrics``), Rerun recordings (``record``, the only importer of rerun)."""
