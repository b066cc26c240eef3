"""The joint branch and bound over the UAVs' trees: the Python driver (``joint``), its
compiled walk (``branch_and_bound``), the two-UAV search over pairs of nodes
(``two_trees``), the trees' groups and aggregates (``groups``), and the last level searched
in parts of its frontier (``in_parts``).
"""
