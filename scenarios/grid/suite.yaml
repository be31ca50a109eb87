# The built-in scenarios: each scene of scenarios/builtin/ heard through each front end listed
# (FrontEndTypes(), sim/front_end.cpp), in the order the suite reports them — the paper's cases
# first, then what goes beyond them. A cell is named after its scene and the front end's suffix:
# geometric adds none, srp-phat "-srp", onset "-onset", gcc-phat "-gcc". The scene files name no
# front end; `diffloc sweep … --param frontend=geometric,onset` walks the same axis for any scene.
- static-clap-nlos: [geometric, srp-phat, onset]
- static-speech-nlos: [geometric, srp-phat, onset]
- moving-clap: [geometric, srp-phat, onset]
- static-clap-los: [geometric, srp-phat]
- static-clap-nlos-tiled: [geometric, srp-phat, onset]
- static-clap-nlos-furnished: [srp-phat, onset]
- static-clap-nlos-offplane: [onset]
- static-clap-nlos-offplane-furnished: [onset]
- partition-clap: [geometric]
- cluttered-clap: [geometric]
- l-corridor-approach: [geometric]
- l-corridor-clap: [geometric, onset]
- l-corridor-clap-walker: [geometric]
- partition-two-talkers: [geometric]
- static-clap-nlos-talker-los: [geometric]
- static-speech-female-nlos-offplane: [onset]
- static-speech-nlos-offplane-furnished: [onset]
- static-speech-nlos-offplane: [onset]
- two-rooms-speech: [geometric, onset]
