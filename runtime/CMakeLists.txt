# isoquad_runtime: dependency-free evaluator (no sources yet)
