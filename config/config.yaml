# spine_model pipeline configuration; every key is described (with its default) in
# workflow/schemas/config.schema.yaml. Override on the command line, e.g.
#   snakemake --cores 2 --config 'model_overrides={"ligament.damping_time": 0.01}'
whiplash:
  peaks_g: [2.5, 4.5, 6.5, 8.5]   # paper: Panjabi bench-top pulses
  duration_ms: 105.0              # paper: triangular, 105 ms
  peak_time_ms: null              # paper gives none: symmetric triangle (peak at 52.5 ms)
  end_time_ms: 300.0
  gravity: false                  # paper: "No gravitational effect is taken into consideration"
  muscles: [none, passive, active]
measured_pulses: []               # e.g. [{name: sled_run1, file: my_pulse.csv, scale: 1.0}]
# Pulses generated from a velocity change (examples, not from a source): both have the velocity change
# of the paper's 8.5 g, 105 ms triangle, 0.5 x 8.5 x 9.81 m/s^2 x 0.105 s = 4.378 m/s = 15.76 km/h
generated_pulses:
  - {name: halfsine_15kmh, shape: half_sine, delta_v_kmh: 15.76, duration_ms: 105.0}
  - {name: trapezoid_15kmh, shape: trapezoid, delta_v_kmh: 15.76, peak_g: 6.0, rise_ms: 20.0, fall_ms: 20.0}
muscles:                          # excitation of the HYOID muscle set: every value a labelled ASSUMPTION
  baseline: 0.0                   # passive: no neural drive (activation at the .osim minimum 0.01)
  latency_ms: 70.0                # reflex latency after pulse onset ("initially unaware occupant")
  rise_time_ms: 30.0              # linear rise of the excitation
  level: 0.2                      # moderate co-contraction of every muscle
  latency_sensitivity_ms: [40.0, 70.0, 100.0]
nbdl:                             # NBDL 15 g frontal volunteers (reference_data/nbdl15g_frontal)
  subjects: [mean, PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
  end_time_ms: 299.0              # the data end at 299 ms
  gravity: true                   # the volunteers sat upright in gravity
  postural_hold: true             # tonic muscles stand-in (spine_model.loading.posture.postural_torques)
  input_cfc: 60.0                 # SAE J211 CFC for sled kinematics
lateral:                          # paper Fig 5; no public data: pulse shape = NBDL 15 g sled pulse scaled
  peak_g: 7.0
  sides: [left, right]
  end_time_ms: 250.0
  gravity: true
vertical:                         # axial loading head-T1; no public cervical data here (model only)
  max_force_N: 250.0              # covers the 223 N compression peak of the Yale bench-top tests (Ivancic 2006)
  load_steps: 25
whole_spine:                      # C0 ... sacrum (spine_model.cases.whole_spine); the seated rear impact: spine_model.cases.seat
  rear_impact_peaks_g: [2.5, 4.5, 6.5]  # triangular sled pulse, the bench-top shape (a stated choice); issue 17 section 4
  rear_impact_muscles: [none, passive]  # passive: thoracolumbar erector spinae + multifidus (MyoTorso)
  rear_impact_head_restraint: [with, without]  # 'without': case name + _nohr
  pulse_duration_ms: 105.0
  end_time_ms: 300.0              # after the pulse onset (the settling phase whole_spine.seat.settle_ms comes first)
  seat: {}                        # pan, hinged seat back, head restraint: every key and its default in the schema
  consistency_peak_g: 8.5         # whiplash pulse at T1: whole spine vs cervical model
  vertical_max_force_N: 200.0     # the passive column collapses between 200 and 400 N
  vertical_load_steps: 20
segment:
  level: C3-C4
  moment_Nm: 1.8                  # paper Fig 6
  shear_force_N: 39.0             # Moroney et al. 1988 (reference_data/moroney1988_segment_loads)
  axial_force_N: 73.6             # Moroney et al. 1988 (reference_data/moroney1988_segment_loads)
  load_steps: 10
calibration:
  load_steps: 12
solver:
  step_size_ms: 0.1
  output_period_ms: 0.5
  spectral_radius: 0.8
model_overrides: {}
# One-at-a-time sensitivity of the 8.5 g response to the parameters that have no public data
# (the assumptions of spine_model/model/data/parameters.csv).
sensitivity:
  - {label: "disc shear stiffness x10", overrides: {disc.k_shear_x: 1.0e+6, disc.k_shear_y: 1.0e+6}}
  - {label: "facet contact stiffness x10", overrides: {facet.stiffness: 5.0e+7}}
  - {label: "facet contact stiffness x0.1", overrides: {facet.stiffness: 5.0e+5}}
  - {label: "all damping times x4 (20 ms)", overrides: {disc.damping_time: 0.02, ligament.damping_time: 0.02, articulation.damping_time: 0.02, facet.damping_time: 0.02}}
  - {label: "disc axial stiffness x2", overrides: {disc.k_axial: 1.9016e+6}}
  - {label: "posterior bony contacts off (clearance +50 mm)", overrides: {bony_contact.extra_gap: 0.05}}
  - {label: "bony contact clearances +1 mm", overrides: {bony_contact.extra_gap: 0.001}}
  - {label: "disc flexion stiffness 30 Nm/rad at every level (not fitted)", overrides: {disc.C2-C3.k_flexion: 30.0, disc.C3-C4.k_flexion: 30.0, disc.C4-C5.k_flexion: 30.0, disc.C5-C6.k_flexion: 30.0, disc.C6-C7.k_flexion: 30.0, disc.C7-T1.k_flexion: 30.0}}
  - {label: "the same plus disc shear stiffness x10", overrides: {disc.C2-C3.k_flexion: 30.0, disc.C3-C4.k_flexion: 30.0, disc.C4-C5.k_flexion: 30.0, disc.C5-C6.k_flexion: 30.0, disc.C6-C7.k_flexion: 30.0, disc.C7-T1.k_flexion: 30.0, disc.k_shear_x: 1.0e+6, disc.k_shear_y: 1.0e+6}}
# Tolerance bands of the validation checks (results/summary/validation.csv). Each band says where
# it comes from. The paper's statements are qualitative or "about"; their bands are engineering
# choices stated here, not experimental scatter (no public per-level data of the bench-top tests).
tolerances:
  head_drop_8.5g_mm:
    lower: -75.0
    upper: -45.0
    source: "paper: peak head drop 'around 6 cm'; band +/-25 % (engineering choice for 'around')"
  time_peak_head_extension_ms:
    lower: 110.0
    upper: 150.0
    source: "paper: maximum head/neck extension 'at approximately 130 ms'; band +/-20 ms (engineering choice)"
  s_shape_upper_flexion_deg:
    lower: 0.0
    upper: 90.0
    source: "paper: around 60 ms the upper levels (C0-C3) are flexed: net C0-C1..C2-C3 rotation at 60 ms > 0"
  s_shape_lower_extension_deg:
    lower: -90.0
    upper: 0.0
    source: "paper: around 60 ms the lower levels (C5-T1) are extended: net C5-C6..C7-T1 rotation at 60 ms < 0"
  c_shape_transition_ms:
    lower: 70.0
    upper: 105.0
    source: "paper: upper levels change from flexion to extension in 75-100 ms; band widened by 5 ms (engineering choice)"
  c_shape_levels_extended:
    lower: 8.0
    upper: 8.0
    source: "paper: C-shape 'with extension at all levels': all 8 levels C0-C1..C7-T1 extended at peak head extension"
  head_rebound_fraction:
    lower: 0.0
    upper: 0.3
    source: "paper: 'the head rebounds almost completely'; at 300 ms at most 30 % of the peak extension remains (engineering choice)"
  head_x_at_pulse_end_mm:
    lower: -1000.0
    upper: 0.0
    source: "paper: during the acceleration the head translates posteriorly relative to T1 (x < 0 at 105 ms)"
  head_z_at_pulse_end_mm:
    lower: -1000.0
    upper: 0.0
    source: "paper: during the acceleration the head translates inferiorly relative to T1 (z < 0 at 105 ms)"
  initial_head_rotation_deg:
    lower: -5.0
    upper: 5.0
    source: "paper: the head first translates backward 'without rotation'; |head rotation| < 5 deg when head x reaches -10 mm (engineering choice)"
  monotonic_fraction:
    lower: 1.0
    upper: 1.0
    source: "paper: 'the more severe the impact, the greater the rotations and translations': every step up in pulse level increases the peak"
  tension_trend_fraction:
    lower: 1.0
    upper: 1.0
    source: "paper Table 1 (paper's model): maximum disc tension decreases from C2-C3 to C6-C7"
  published_peak_factor:
    lower: 1.0
    upper: 2.0
    source: "engineering choice: within a factor of 2 of the Yale bench-top peak (a different set-up: pulses, head, muscle force replication), indicative only"
  calibration_rom_error_deg:
    lower: -1.5
    upper: 1.5
    source: "engineering choice: model rotation at +/-1 Nm within 1.5 deg of the Panjabi 2001 mean (the digitised means carry no SD)"
  muscle_trend_fraction:
    lower: 1.0
    upper: 1.0
    source: "paper Table 1 and text (paper's model): the statement holds at every level C2-C3..C6-C7"
  compression_similar_fraction:
    lower: 0.0
    upper: 0.25
    source: "engineering choice: 'similar' compression = within 25 % of the no-muscle value (paper Table 1: passive is 4-15 % above none)"
  muscle_head_rotation_change_deg:
    lower: -10.0
    upper: 10.0
    source: "paper: muscles 'do not significantly alter the head and cervical spine rotations'; band +/-10 deg on the peak head extension (engineering choice)"
  muscle_disc_force_change_N:
    lower: 20.0
    upper: 1.0e+6
    source: "paper: disc forces 'considerably affected' by muscle tensioning; at least 20 N change at some level (engineering choice; the paper's Table 1 changes reach 128 N in tension, 170 N in compression)"
  thoracolumbar_rotation_error_deg:
    lower: -1.5
    upper: 1.5
    source: "engineering choice: the cervical calibration band, model rotation at the largest measured moment within 1.5 deg of the data (Yamamoto 1989, Wilke 2017)"
  thoracolumbar_axial_error_mm:
    lower: -0.1
    upper: 0.1
    source: "engineering choice: model displacement at 160 N within 0.1 mm of Panjabi 1976 (the digitised flexibilities step by 1/116 mm per 1000 N)"
  whole_spine_consistency:
    lower: 0.0
    upper: 0.01
    source: "consistency: with T1 driven the same way the whole-spine and cervical models must agree; 0.01 deg / 0.01 mm (engineering choice, far below any physical effect)"
  iso18571_overall:
    lower: 0.58
    upper: 1.0
    source: "ISO/TS 18571:2014 grades: > 0.58 is 'fair' or better; required of every ISO score (engineering choice of the minimum grade)"
  nbdl_peak_sd:
    lower: -2.0
    upper: 2.0
    source: "experimental scatter: within the mean +/- 2 SD of the peaks of the NBDL volunteer runs of the same series (values in SD units)"
  lateral_mirror_error_mm:
    lower: 0.0
    upper: 0.001
    source: "bilateral symmetry: a pulse to the right mirrors a pulse to the left; 1 micrometre allows round-off only"
# Uncertainty bands and global sensitivity (spine_model.studies.uncertainty; ranges and sources in
# spine_model/model/data/uncertainty_ranges.csv). lhs: N runs per case; sobol: N (D + 2) runs (D = 18 variables).
uncertainty:
  samples: 64
  method: lhs
  cases: [whiplash_8.5g_none, nbdl15g_frontal_mean_nomuscles]  # no-muscle cases: about 3-5 s per sample each
  batch_size: 16
  seed: 1
  ranges: spine_model/model/data/uncertainty_ranges.csv
report:
  build: true
