"""A flight of one case: the scenario, the failure states, the loops and their autopilot, the
trimmed start and the restart from it, the simulator, the case as a job opens it, its
metrics, its validity and its replay script.
"""
