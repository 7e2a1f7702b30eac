"""Controller tuning: the relay experiment and Ziegler-Nichols rules, the refinement (a search
on the linear surrogate, polished in JSBSim), the gain margins and the gains table.
"""
