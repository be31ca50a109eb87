# The diffloc preset: this project's defaults (docs/design.md §5.2; the decision records in
# docs/decisions/ say why each differs from the paper). A parameter file like any other (diffloc
# keys explains each key); a preset sets exactly the keys below, and a key given beside it, in a
# parameter file or on the command line, overrides it. These are also the options' defaults, and a
# test holds them equal.
likelihood: product      # each ray's ε-mixture density, multiplied over the rays
epsilon: 0.2             # the mixture's floor ε
convergence: axis        # the cloud's longest axis √λ_max against σ_axis
draw: rays               # new particles drawn near the window's rays
delays: auto             # the delays between arrivals, when the observations carry them
direction_spread: sigma_theta
edge_reach_m: 1          # an edge within 1 m of a ray's hit point still diffracts it
r_0: 1                   # no particle within 1 m of the array (2026-12-20-keep-away-from-the-array)
hold_s: 2                # a silent window repeats the last estimate (2026-12-24-hold-through-silence)
