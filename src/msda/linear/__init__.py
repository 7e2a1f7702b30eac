"""Linear analysis: the aircraft linearized about a trim, its modes and the reachability of
each failure state.
"""
