# Small, fast configuration for the end-to-end test (tests/workflow/test_pipeline.py), merged by Snakemake
# over config/config.yaml: only the keys that differ. 0.2 ms time step (the test checks it agrees
# with the production 0.1 ms: within 3 % on the head translations and with the same pass / fail
# status on every validation row it shares with the stored production run), one sensitivity run,
# two NBDL 15 g inputs (the mean and one subject), the NBDL 8 g mean and two reflex latencies.
# Use: snakemake --cores 2 --configfile .test/config/config.yaml
solver:
  step_size_ms: 0.2
muscles:
  latency_sensitivity_ms: [40.0, 100.0]
nbdl:
  subjects: [mean, PID1635]
  subjects_8g: [mean]
sensitivity:
  - {label: "disc shear stiffness x10", overrides: {disc.k_shear_x: 1.0e+6, disc.k_shear_y: 1.0e+6}}
uncertainty:                      # a tiny sweep: 4 Latin-hypercube samples + the nominal run, 8.5 g only
  samples: 4
  cases: [whiplash_8.5g_none]
  batch_size: 3
whole_spine:                      # the seated rear impact at 4.5 g with the head restraint only (12 cases in production)
  rear_impact_peaks_g: [4.5]
  rear_impact_head_restraint: [with]
