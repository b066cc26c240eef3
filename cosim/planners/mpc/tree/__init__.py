"""One UAV's tree of input sequences: the builder (``builder``) and its compiled level
kernel (``grow``), in one file so that numba's cache sees every function it inlines.
"""
