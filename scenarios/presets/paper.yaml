# The paper preset: the method as An et al. publish it (docs/design.md §5.2). A parameter file like
# any other (diffloc keys explains each key); a preset sets exactly the keys below, and a key given
# beside it, in a parameter file or on the command line, overrides it.
likelihood: sum          # the sum of ray-to-particle densities over the window
epsilon: 0.2             # unused by sum; kept so that a later likelihood key starts from one value
convergence: det         # the paper's generalized variance det(Σ) against σ_c
draw: uniform            # new particles uniform in free space
delays: off              # the delays between arrivals are not in the paper
direction_spread: sigma_theta
edge_reach_m: 0          # an edge behind the surface a ray hits does not diffract it
r_0: 0.5                 # no particle within 0.5 m of the array
hold_s: 0                # a silent window reports nothing
