physics: {timestep_s: 0.001, substeps: 3}
