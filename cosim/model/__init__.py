"""The paper's model, pure numpy/numba: terrain p(x, y) and line of sight (``terrain``,
``los_kernel``; files in ``dem``), UAV kinematics and constraints (2)-(4) (``uav``), the
camera cone (5) with line of sight (``visibility``), QoS and objective (7) (``objective``)."""
