"""Road traffic: SUMO's files and snapshots (``sumo_files``), the libsumo session (``session``,
the only importer of libsumo), networks and draping (``roads``), route prediction
(``predict``) and what the team knows (``information``)."""
