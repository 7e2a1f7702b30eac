"""Model variants against the main model: which Table 2 entry makes a verdict differ (the
attribution).
"""
