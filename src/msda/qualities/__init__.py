"""Flying qualities and checks against published figures: steady flight, stall speed, VMCA, and
the MIL-F-8785C levels of the modes.
"""
