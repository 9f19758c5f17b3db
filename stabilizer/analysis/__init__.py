"""Analyses of a model at its parameters: harmonic-balance response curves (:mod:`.response`),
linear statistics in irregular seas (:mod:`.irregular`), the full nonlinear equations
(:mod:`.nonlinear`) and tuning (:mod:`.tuning`)."""
