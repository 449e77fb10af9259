$schema: "https://json-schema.org/draft/2020-12/schema"
description: "Configuration of the spine_model pipeline (config/config.yaml). Every key has a default. Every number must be finite: the type 'number' is checked as a finite number (spine_model.cases.config.FiniteValidator), so .nan and .inf are rejected; values given on the command line (--config) are read by these types."
type: object
additionalProperties: false
properties:
  whiplash:
    description: Bench-top whiplash sled (paper Figs 7-18) - T1 translates along x, triangular pulse, no muscles.
    type: object
    additionalProperties: false
    default: {}
    properties:
      peaks_g:
        description: Peak T1 accelerations [g] (1 g = 9.81 m/s^2); one case whiplash_<peak>g_none each.
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 50}
        minItems: 1
        default: [2.5, 4.5, 6.5, 8.5]
      duration_ms:
        description: Duration of the triangular pulse [ms] (paper - 105 ms).
        type: number
        exclusiveMinimum: 0
        default: 105.0
      peak_time_ms:
        description: Time of the pulse peak [ms]; null = mid-pulse (symmetric triangle, the paper gives no peak time).
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
      end_time_ms:
        description: Simulated time [ms] (at least 300 ms for the paper's figures).
        type: number
        exclusiveMinimum: 0
        maximum: 2000
        default: 300.0
      gravity:
        description: Apply gravity (-z, 9.81 m/s^2); the paper's bench-top cases have none.
        type: boolean
        default: false
      muscles:
        description: Muscle states to run - none (ligamentous), passive (HYOID muscles, baseline excitation), active (reflex activation after a latency; the paper's open-loop "active"), controlled (option, not the paper's - the closed-loop controller of nbdl.controller); one case whiplash_<peak>g_<state> per peak and state.
        type: array
        items: {enum: [none, passive, active, controlled]}
        minItems: 1
        uniqueItems: true
        default: [none, passive, active]
  measured_pulses:
    description: Measured T1 pulses from CSV files (header time_ms|time_s and accel_g|accel_m_per_s2); one case whiplash_<name>_none each.
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [name, file]
      properties:
        name: {description: "Case label (letters, digits, underscore)", type: string, pattern: "^[A-Za-z0-9_]+$"}
        file: {description: "Path of the CSV file (relative to the repository root)", type: string}
        scale: {description: "Factor applied to the acceleration", type: number, default: 1.0}
  generated_pulses:
    description: "T1 pulses generated from a velocity change (spine_model.loading.pulses): a half sine or a trapezoid, given by delta_v_kmh with peak_g or duration_ms (exactly one; the other follows from the velocity change), the trapezoid also by rise_ms and fall_ms; one case whiplash_<name>_none each, its pulse written to results/cases/<case>/input.csv."
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [name, shape, delta_v_kmh]
      properties:
        name: {description: "Case label (letters, digits, underscore); unique among the whiplash pulses", type: string, pattern: "^[A-Za-z0-9_]+$"}
        shape: {description: "half_sine - a(t) = A sin(pi t / T); trapezoid - linear rise, plateau, linear fall", enum: [half_sine, trapezoid]}
        delta_v_kmh: {description: "Velocity change of the pulse [km/h] (the integral of the acceleration)", type: number, exclusiveMinimum: 0}
        peak_g: {description: "Peak acceleration [g] (1 g = 9.81 m/s^2); give this or duration_ms", type: number, exclusiveMinimum: 0, maximum: 50}
        duration_ms: {description: "Duration of the pulse [ms]; give this or peak_g", type: number, exclusiveMinimum: 0, maximum: 2000}
        rise_ms: {description: "Trapezoid only - linear rise from 0 to the plateau [ms] (0 for a step)", type: number, minimum: 0}
        fall_ms: {description: "Trapezoid only - linear fall from the plateau to 0 [ms] (0 for a step)", type: number, minimum: 0}
  muscles:
    description: Excitation of the HYOID muscle set (spine_model.mbs.musculature.ExcitationProfile); every value is a labelled assumption (no reflex data in the sources).
    type: object
    additionalProperties: false
    default: {}
    properties:
      baseline:
        description: Excitation u0 [-] of both states before the reflex (passive - the whole run); 0 = no neural drive, activation at the .osim minimum 0.01.
        type: number
        minimum: 0
        maximum: 1
        default: 0.0
      latency_ms:
        description: Reflex latency [ms] after pulse onset (t = 0) before the active state's excitation rises.
        type: number
        minimum: 0
        default: 70.0
      rise_time_ms:
        description: Linear rise [ms] of the active excitation from the baseline to the level.
        type: number
        minimum: 0
        default: 30.0
      level:
        description: Active excitation [-] after the rise, every muscle.
        type: number
        minimum: 0
        maximum: 1
        default: 0.2
      latency_sensitivity_ms:
        description: Latencies [ms] of the 8.5 g active-muscle sensitivity runs (results/summary/muscle_latency_sensitivity.csv).
        type: array
        items: {type: number, minimum: 0}
        default: [40.0, 70.0, 100.0]
  nbdl:
    description: NBDL 15 g frontal volunteer cases (paper Fig 4) - T1 driven by the measured T1 motion, one case nbdl15g_frontal_<subject> per subject.
    type: object
    additionalProperties: false
    default: {}
    properties:
      subjects:
        description: Inputs to run - 'mean' (the point-wise mean T1 motion) and/or NBDL test ids (PID1635 ... PID1644).
        type: array
        items: {enum: [mean, PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]}
        minItems: 1
        uniqueItems: true
        default: [mean, PID1635, PID1636, PID1637, PID1638, PID1639, PID1641, PID1644]
      end_time_ms:
        description: Simulated time [ms]; the data end at 299 ms.
        type: number
        exclusiveMinimum: 0
        maximum: 299
        default: 299.0
      gravity:
        description: Apply gravity (-z, 9.81 m/s^2); the volunteers sat upright in gravity.
        type: boolean
        default: true
      postural_hold:
        description: Hold the upright posture against gravity by constant moment pairs per level (stand-in for tonic muscles; spine_model.loading.posture.postural_torques); false lets the ligamentous neck hang under gravity.
        type: boolean
        default: true
      input_cfc:
        description: SAE J211 channel frequency class [Hz] of the low-pass filter applied to the measured T1 inputs (60 = the class for sled kinematics).
        type: number
        exclusiveMinimum: 0
        default: 60.0
      subjects_8g:
        description: NBDL 8 g frontal inputs to run (reference_data/nbdl8g_frontal; cases nbdl8g_frontal_<input>) - 'mean' and/or NBDL test numbers.
        type: array
        items: {enum: [mean, test_1587, test_1588, test_1590, test_1592, test_1593, test_1594, test_1595, test_1596, test_1597, test_1649]}
        uniqueItems: true
        default: [mean, test_1587, test_1588, test_1590, test_1592, test_1593, test_1594, test_1595, test_1596, test_1597, test_1649]
      muscles:
        description: Muscle variants of every NBDL and lateral case - 'controlled' (the 72 HYOID muscles hold the head under gravity and react under the closed-loop controller; case names without suffix) and/or 'none' (no muscles, postural moments; the sensitivity cases <case>_nomuscles).
        type: array
        items: {enum: [controlled, none]}
        minItems: 1
        uniqueItems: true
        default: [controlled, none]
      controller:
        description: Closed-loop neck-muscle controller (spine_model.mbs.musculature.NeckController); defaults calibrated on the NBDL 8 g mean input with the curved muscle paths (objective - the mean ISO/TS 18571 overall score of the six head channels, 0.7742 at the defaults; the best row of spine_model/model/data/nbdl_controller_calibration.csv with curved_muscle_paths true, written by scripts/calibrate_controller.py); validated on NBDL 15 g, never fitted to it.
        type: object
        additionalProperties: false
        default: {}
        properties:
          head_angle_gain:
            description: Head-in-space pitch feedback gain K_p [1/rad] (excitation per rad of head flexion; extensors +, flexors -).
            type: number
            minimum: 0
            default: 0.2639
          head_rate_gain:
            description: Head pitch rate feedback gain K_d [s/rad].
            type: number
            minimum: 0
            default: 0.9745
          length_gain:
            description: Muscle-length (spindle) feedback gain K_l [excitation per optimal fibre length of stretch beyond rest].
            type: number
            minimum: 0
            default: 2.574
          delay_ms:
            description: Neural delay of all feedback loops [ms] (the calibration searched 10-60 ms, an ASSUMPTION range; the default sits at its lower bound).
            type: number
            minimum: 0
            maximum: 200
            default: 10.0
          co_contraction:
            description: Pre-impact co-contraction - target activation of every muscle in the tonic static optimisation [-].
            type: number
            minimum: 0
            maximum: 1
            default: 0.05857
          head_acceleration_gain:
            description: Head linear acceleration (otolith-type vestibular) feedback gain K_a [excitation per g of head CG acceleration in the head frame; a deceleration drives the extensors]. Calibrated to 0 - with the straight paths the simplex best K_a 0.2 scored 0.7907 on NBDL 8 g against 0.7914 without it; with the curved paths the simplex stayed at 0.
            type: number
            minimum: 0
            default: 0.0
      curved_muscle_paths:
        description: Curved neck-muscle paths in the NBDL and lateral cases (spine_model.mbs.muscle_via) - every muscle tied by a via point to each cervical vertebra it passes, at its rest path (ASSUMPTION after the curved muscles of van der Horst 2002; the straight HYOID lines lose the lower-neck extensor moment arm in flexion, docs/diagnosis_nbdl_controller.md). false - the straight HYOID paths (sensitivity).
        type: boolean
        default: true
  lateral:
    description: 7 g lateral case (paper Fig 5), toward the left and the right (one case nbdl7g_lateral_<side> each); no public lateral data - the pulse shape is a labelled assumption.
    type: object
    additionalProperties: false
    default: {}
    properties:
      peak_g:
        description: Peak lateral T1 acceleration [g] (paper - 7 g).
        type: number
        exclusiveMinimum: 0
        maximum: 50
        default: 7.0
      sides:
        description: Directions of the T1 acceleration; both are needed for the mirror-symmetry check.
        type: array
        items: {enum: [left, right]}
        minItems: 1
        uniqueItems: true
        default: [left, right]
      end_time_ms:
        description: Simulated time [ms] (within the 299 ms of the pulse shape).
        type: number
        exclusiveMinimum: 0
        maximum: 299
        default: 250.0
      gravity:
        description: Apply gravity (-z) with the postural moments.
        type: boolean
        default: true
  vertical:
    description: Vertical (axial) loading of head-T1, T1 fixed and the head guided vertically (cases vertical_compression, vertical_tension).
    type: object
    additionalProperties: false
    default: {}
    properties:
      max_force_N:
        description: Largest axial force [N] (compression or tension).
        type: number
        exclusiveMinimum: 0
        maximum: 5000
        default: 250.0
      load_steps:
        description: Static load steps (the force-displacement curve has one point per step).
        type: integer
        minimum: 2
        default: 25
  whole_spine:
    description: Whole-spine cases (C0 ... sacrum) - rear impact of the seated spine, the T1-driven consistency check, vertical loading of the thoracolumbar column.
    type: object
    additionalProperties: false
    default: {}
    properties:
      rear_impact_peaks_g:
        description: Peaks [g] of the triangular sled pulses of the seated rear impact (the bench-top shape); cases rear_impact_whole_spine_<peak>g[_passive][_nohr].
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 50}
        default: [2.5, 4.5, 6.5]
      rear_impact_muscles:
        description: Muscle states of the rear impact; 'none' = case rear_impact_whole_spine_<peak>g, 'passive' = rear_impact_whole_spine_<peak>g_passive with the thoracolumbar erector spinae and multifidus (spine_model.cases.whole_spine.thoracolumbar_musculature).
        type: array
        items: {type: string, enum: [none, passive]}
        minItems: 1
        uniqueItems: true
        default: [none, passive]
      pulse_duration_ms:
        description: Duration [ms] of the triangular sled pulse.
        type: number
        exclusiveMinimum: 0
        default: 105.0
      end_time_ms:
        description: Simulated time [ms] of the rear impact after the pulse onset (the settling phase whole_spine.seat.settle_ms runs first).
        type: number
        exclusiveMinimum: 0
        maximum: 2000
        default: 300.0
      rear_impact_head_restraint:
        description: Head-restraint states of the seated rear impact; 'with' = case rear_impact_whole_spine_<peak>g[_passive], 'without' = the same name + '_nohr' (spine_model.cases.seat.Seat).
        type: array
        items: {type: string, enum: [with, without]}
        minItems: 1
        uniqueItems: true
        default: [with, without]
      seat:
        description: The seat of the rear impact (spine_model.cases.seat) - pan, hinged seat back, optional head restraint; frictionless compression-only contacts (quadratic toe, then linear, Kelvin-Voigt damping). No seat, foam or back-tissue data is in ../shared - every value is an ASSUMPTION, its range is the schema's minimum / maximum.
        type: object
        additionalProperties: false
        default: {}
        properties:
          recline_deg:
            description: "Seat-back recline from the vertical; the occupant's back line (least-squares line through the T1-L5 spinous tips) lies on it. ASSUMPTION (a typical car seat-back angle; no seat data in ../shared), range 5-40 deg."
            x-unit: "deg"
            type: number
            minimum: 5.0
            maximum: 40.0
            default: 23.0
          pan_angle_deg:
            description: "Seat-pan angle to the horizontal, front up. ASSUMPTION, range 0-25 deg."
            x-unit: "deg"
            type: number
            minimum: 0.0
            maximum: 25.0
            default: 12.0
          pan_point_half_spacing_mm:
            description: "Half the left-right spacing of the pan contact points under the pelvis (the ischial tuberosities). ASSUMPTION, range 30-90 mm."
            x-unit: "mm"
            type: number
            minimum: 30.0
            maximum: 90.0
            default: 60.0
          pan_point_fore_aft_mm:
            description: "Fore / aft offset of the pan contact points from the pelvis CG (front and rear pair; no thighs in the model). ASSUMPTION, range 10-100 mm."
            x-unit: "mm"
            type: number
            minimum: 10.0
            maximum: 100.0
            default: 40.0
          pan_point_depth_mm:
            description: "Depth of the pan contact points below the pelvis (sacrum body) CG. ASSUMPTION, range 50-130 mm."
            x-unit: "mm"
            type: number
            minimum: 50.0
            maximum: 130.0
            default: 90.0
          pan_stiffness_N_per_mm:
            description: "Linear stiffness of each of the 4 pan contacts (cushion + buttock tissue). ASSUMPTION, range 5-500 N/mm."
            x-unit: "N/mm"
            type: number
            minimum: 5.0
            maximum: 500.0
            default: 50.0
          pan_toe_mm:
            description: "Quadratic toe of the pan contacts before the linear stiffness. ASSUMPTION, range 0.5-30 mm."
            x-unit: "mm"
            type: number
            minimum: 0.5
            maximum: 30.0
            default: 5.0
          pan_shear_stiffness_N_per_mm:
            description: "Tangential (shear) stiffness of each pan contact - the pelvis sticks to the cushion (no sliding; the friction limit is not checked), cushion and buttock-tissue shear as a linear spring. ASSUMPTION, range 1-200 N/mm."
            x-unit: "N/mm"
            type: number
            minimum: 1.0
            maximum: 200.0
            default: 20.0
          back_half_width_mm:
            description: "Half the left-right spacing of the two seat-back contacts per body (the back's posterior surface across its width: paraspinal muscles, scapulae). ASSUMPTION, range 0-150 mm."
            x-unit: "mm"
            type: number
            minimum: 0.0
            maximum: 150.0
            default: 50.0
          back_stiffness_N_per_mm:
            description: "Linear stiffness of each seat-back contact (2 per body T1-L5 and the sacrum, 36 contacts: 360 N/mm in all; foam + back tissue). ASSUMPTION, range 1-200 N/mm."
            x-unit: "N/mm"
            type: number
            minimum: 1.0
            maximum: 200.0
            default: 10.0
          back_toe_mm:
            description: "Quadratic toe of the seat-back contacts. ASSUMPTION, range 0.5-30 mm."
            x-unit: "mm"
            type: number
            minimum: 0.5
            maximum: 30.0
            default: 5.0
          back_height_mm:
            description: "Seat-back height from the hinge along the back line (its top edge; the head counts as behind the seat back only below it). ASSUMPTION, range 400-900 mm."
            x-unit: "mm"
            type: number
            minimum: 400.0
            maximum: 900.0
            default: 600.0
          damping_time_ms:
            description: "Kelvin-Voigt time constant of every seat contact (the order of the model's other damping times). ASSUMPTION, range 0-50 ms."
            x-unit: "ms"
            type: number
            minimum: 0.0
            maximum: 50.0
            default: 10.0
          hinge_stiffness_Nm_per_rad:
            description: "Rotational stiffness of the seat-back hinge (recliner + frame). ASSUMPTION, range 200-20000 N m/rad."
            x-unit: "N m/rad"
            type: number
            minimum: 200.0
            maximum: 20000.0
            default: 2000.0
          hinge_damping_Nms_per_rad:
            description: "Rotational damping of the seat-back hinge. ASSUMPTION, range 0-500 N m s/rad."
            x-unit: "N m s/rad"
            type: number
            minimum: 0.0
            maximum: 500.0
            default: 20.0
          back_mass_kg:
            description: "Mass of the seat back, lumped at the hinge (its weight and inertial load carried by the hinge). ASSUMPTION, range 1-30 kg."
            x-unit: "kg"
            type: number
            minimum: 1.0
            maximum: 30.0
            default: 8.0
          back_inertia_kgm2:
            description: "Rotational inertia of the seat back about the hinge. ASSUMPTION (8 kg at about 0.3 m), range 0.05-5 kg m^2."
            x-unit: "kg m^2"
            type: number
            minimum: 0.05
            maximum: 5.0
            default: 0.8
          head_depth_mm:
            description: "Distance from the head CG to the back of the head along the seat-back normal (the head-restraint contact point). ASSUMPTION (about half a head length), range 70-120 mm."
            x-unit: "mm"
            type: number
            minimum: 70.0
            maximum: 120.0
            default: 100.0
          head_restraint_half_height_mm:
            description: "The head-restraint contact points on the back of the head lie this far above and below the head CG height, along the seat back (two points, so that the head cannot turn back about one). ASSUMPTION, range 10-80 mm."
            x-unit: "mm"
            type: number
            minimum: 10.0
            maximum: 80.0
            default: 40.0
          head_restraint_backset_mm:
            description: "Gap along the seat-back normal between the back of the head and the head restraint in the settled posture (backset; the restraint is placed after the settling phase). ASSUMPTION, range 0-150 mm."
            x-unit: "mm"
            type: number
            minimum: 0.0
            maximum: 150.0
            default: 50.0
          head_restraint_stiffness_N_per_mm:
            description: "Linear stiffness of the head-restraint contact (foam). ASSUMPTION, range 2-300 N/mm."
            x-unit: "N/mm"
            type: number
            minimum: 2.0
            maximum: 300.0
            default: 30.0
          head_restraint_toe_mm:
            description: "Quadratic toe of the head-restraint contact. ASSUMPTION, range 0.5-30 mm."
            x-unit: "mm"
            type: number
            minimum: 0.5
            maximum: 30.0
            default: 5.0
          settle_damping_time_ms:
            description: "Time constant of the dynamic relaxation of the settling phase (spine_model.cases.seat.SettlingDamper - every occupant body damped to the sled by m/tau and I/tau until the pulse onset, zero afterwards). Stated choice (numerical, no physical value), range 2-200 ms."
            x-unit: "ms"
            type: number
            minimum: 2.0
            maximum: 200.0
            default: 20.0
          settle_ms:
            description: "Settling phase under gravity before the pulse (a dynamic run with the settling damper; the outputs start at the pulse onset). Stated choice; the largest body speed at its end is reported (metric settled_max_speed_m_s) and warned about above 0.05 m/s (not settled)."
            x-unit: "ms"
            type: number
            minimum: 20.0
            maximum: 2000.0
            default: 400.0
      consistency_peak_g:
        description: Peak [g] of the whiplash pulse applied at T1 of the whole-spine model and of the cervical model.
        type: number
        exclusiveMinimum: 0
        default: 8.5
      vertical_max_force_N:
        description: Largest axial force [N] at T1 (sacrum fixed).
        type: number
        exclusiveMinimum: 0
        default: 200.0
      vertical_load_steps:
        description: Static load steps of the vertical loading.
        type: integer
        minimum: 2
        default: 20
  segment:
    description: Motion-segment load cases (paper Fig 6) - lower vertebra fixed, static.
    type: object
    additionalProperties: false
    default: {}
    properties:
      level: {description: "Motion segment", type: string, enum: [C2-C3, C3-C4, C4-C5, C5-C6, C6-C7, C7-T1], default: C3-C4}
      moment_Nm: {description: "Pure moment [Nm] of the rotational loads (paper - 1.8 Nm)", type: number, exclusiveMinimum: 0, default: 1.8}
      shear_force_N: {description: "Shear force [N] (Moroney 1988 - 39 N)", type: number, exclusiveMinimum: 0, default: 39.0}
      axial_force_N: {description: "Tension / compression force [N] (Moroney 1988 - 73.6 N)", type: number, exclusiveMinimum: 0, default: 73.6}
      load_steps: {description: "Static load steps", type: integer, minimum: 1, maximum: 200, default: 10}
  calibration:
    description: Calibration to Panjabi 2001 (+/-1 Nm pure moments, C0-C1 ... C6-C7).
    type: object
    additionalProperties: false
    default: {}
    properties:
      load_steps: {description: "Static load steps per +/- moment", type: integer, minimum: 3, maximum: 200, default: 12}
  solver:
    description: Time integration (implicit generalized-alpha, modified Newton).
    type: object
    additionalProperties: false
    default: {}
    properties:
      step_size_ms: {description: "Time step [ms]", type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1}
      output_period_ms: {description: "Output period of the time series [ms]", type: number, exclusiveMinimum: 0, default: 0.5}
      spectral_radius: {description: "Generalized-alpha spectral radius (numerical damping)", type: number, minimum: 0, maximum: 1, default: 0.8}
  model_overrides:
    description: Model parameter overrides by name (see spine_model/model/data/parameters.csv), applied to every case.
    type: object
    default: {}
    additionalProperties: {type: number}
  sensitivity:
    description: One-at-a-time sensitivity runs of the 8.5 g case (results/summary/sensitivity.csv); each has a label and model overrides.
    type: array
    default: []
    items:
      type: object
      additionalProperties: false
      required: [label, overrides]
      properties:
        label: {description: "Row label", type: string, minLength: 1}
        overrides: {description: "Model parameter overrides by name", type: object, additionalProperties: {type: number}}
  tolerances:
    description: Tolerance bands of the validation checks; each names where its band comes from.
    type: object
    default: {}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [lower, upper, source]
      properties:
        lower: {type: number}
        upper: {type: number}
        source: {type: string, minLength: 1}
  uncertainty:
    description: "Uncertainty bands and global sensitivity (spine_model.studies.uncertainty, report chapter 'Uncertainty bands'): every variable of the range table is sampled (SALib), each listed case is run once per sample with the sampled model overrides (over model_overrides), in batches of samples per Snakemake job; results under results/uncertainty/<case>/."
    type: object
    additionalProperties: false
    default: {}
    properties:
      samples:
        description: "Base sample size N of the design. lhs - N Latin-hypercube runs per case; sobol - Saltelli's scheme, N (D + 2) runs per case for D variables (a power of 2 keeps the Sobol' sequence balanced). Plus one nominal run per case. 1000 or more work; the cost is about 3 s per run of the 8.5 g case without muscles, about 30 s with muscles."
        type: integer
        minimum: 2
        default: 64
      method:
        description: "Design and indices - lhs (Latin hypercube; first-order Sobol indices by RBD-FAST) or sobol (Saltelli sampling; first-order and total Sobol indices with bootstrap confidence intervals)."
        enum: [lhs, sobol]
        default: lhs
      cases:
        description: "Cases to sweep, names of this run's case registry (families whiplash and nbdl_frontal; results/cases/<case>). Default the 8.5 g whiplash case and NBDL 15 g mean input, both without muscles (a muscle NBDL case costs about 30 s per sample: 64 samples would add half an hour). [] runs no sweep."
        type: array
        items: {type: string}
        uniqueItems: true
        default: [whiplash_8.5g_none, nbdl15g_frontal_mean_nomuscles]
      batch_size:
        description: "Samples per Snakemake job (the nominal run is sample 0 of the first batch); each job reads the sample file and writes its own batch result."
        type: integer
        minimum: 1
        default: 16
      seed:
        description: "Seed of the sampling (and of the bootstrap of the indices)."
        type: integer
        minimum: 0
        default: 1
      ranges:
        description: "Range table of the sampled variables (relative to the repository) - name, parameters, kind, low, high, distribution, source; checked against the parameter tables."
        type: string
        minLength: 1
        default: spine_model/model/data/uncertainty_ranges.csv
  report:
    description: Report build options.
    type: object
    additionalProperties: false
    default: {}
    properties:
      build: {description: "Build the Jupyter Book", type: boolean, default: true}
