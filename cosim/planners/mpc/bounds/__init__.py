"""Upper bounds of objective (7) that the exact search cuts with.
"""
