# docs/tutorials/04-study.md: how damage grows with the lithotripter's peak pressure. Four runs of
# study_base.yaml, the em-lithotripter pulse (52 MPa) scaled by 0.6, 0.8, 1 and 1.25.
name: tutorial-study
base: study_base.yaml
vary:
  shock.waveform.scale: [0.6, 0.8, 1, 1.25]
plot:
  - {x: shock.p_max, y: [damage.D_avg, stress.sigma_max.value]}
  - {x: energy.E_T, y: [fracture.eroded]}
