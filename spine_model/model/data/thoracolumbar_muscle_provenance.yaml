description: 'Thoracolumbar erector spinae (iliocostalis IL_*, longissimus LTpT_* / LTpL_*) and multifidus
  (MF_*) of spine_model: parameters, paths at the default pose and resting state, derived from the MyoTorso
  MJCF model (MyoBack, converted from Christophy et al. 2012).'
generated_by: derivation/thoracolumbar_muscles.py (deterministic; imports derivation/thoracolumbar_geometry.py
  and derivation/muscles.py)
outputs:
- spine_model/model/data/thoracolumbar_muscles.csv
- spine_model/model/data/thoracolumbar_muscle_paths.csv
- spine_model/model/data/thoracolumbar_muscle_provenance.yaml
source:
  model: 'MyoTorso (MuJoCo MJCF): torso/assets/myotorso_chain.xml (bodies, sites) and torso/assets/myotorso_assets.xml
    (spatial tendons, general muscle actuators)'
  citation: 'Walia R et al. (2025) MyoBack: a musculoskeletal model of the human back with integrated
    exoskeleton, bioRxiv doi:10.1101/2025.03.13.643057; converted from Christophy M, Faruk Senan NA, Lotz
    JC, O''Reilly OM (2012) Biomech Model Mechanobiol 11:19-34 (Lumbar_C_210)'
  repository: MyoHub/myo_sim, folder torso/
  commit: 2cef885481677742e4d19adb934b1b7be438cf6a
  licence: Apache-2.0 (LICENSE, XML headers)
  files:
  - path: reference_sources/myo_sim_MyoTorso/README.md
    sha1: ae08b02e79864b565d1c0f2e043a6206a57bca74
  - path: reference_sources/myo_sim_MyoTorso/LICENSE
    sha1: 7df059597099bb7dcf25d2a9aedfaf4465f72d8d
  - path: reference_sources/myo_sim_MyoTorso/torso/assets/myotorso_chain.xml
    sha1: d1f350a575643de86274552f101c2a61e12e97a5
  - path: reference_sources/myo_sim_MyoTorso/torso/assets/myotorso_assets.xml
    sha1: 75726909dd369a28987a610779464b153f840038
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic1_s.stl
    sha1: e00c01f6de4b190b769d20dba4896b865d467f3b
  - path: reference_sources/myo_sim_MyoTorso/meshes/thorax.stl
    sha1: 760f105fe95fb6402ad1fd1b2a16dfd05c94ccfa
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim
    sha1: 1850e8f892aad97d2921fc5e03c59533a80311af
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/tlspine.vtp
    sha1: 897b06d1551986edbe9465f7eefb383c37ba055d
  note: the HYOID .osim / tlspine.vtp and the MyoTorso meshes are read only through derivation/thoracolumbar_geometry.py
    (registration onto our T1, vertebral body centres, bone distance check)
  scope: 126 of the 210 actuators (prefixes IL_, LTpT_, LTpL_, MF_); psoas, quadratus lumborum, obliques
    and rectus abdominis are not part of this set
  christophy_original_values: 'not available: the Christophy 2012 .osim in shared/ (kinematicPassengerModel_Christophy2012_Mortensen)
    is skeleton-only; no file in shared/ states the original optimal fibre / tendon slack lengths'
columns:
  thoracolumbar_muscles.csv:
    name: MJCF actuator name (verbatim; suffix _r right, _l left)
    group: iliocostalis (IL_), longissimus (LTpT_ pars thoracis, LTpL_ pars lumborum), multifidus (MF_)
    side: right (_r, y < 0) / left (_l, y > 0); checked
    max_isometric_force_N: pair mean of gainprm[2] (force) [N], not scaled
    optimal_fibre_length_m: 'see parameters: class source = pair mean of (LR1 - LR0)/(range1 - range0)
      x s; class fallback = mtu_length_rest / l~0 [m]'
    tendon_slack_length_m: rigid tendon length; class source = pair mean of LR0 - range0 L0 x s; class
      fallback = 0 [m]
    pennation_at_optimal_rad: 0 (MuJoCo muscles have no pennation)
    n_points: sites of the spatial tendon (wrap geoms not counted)
    included: true / false (see note)
    note: exclusion reason, parameter class (and why), thoracic body of the torso points, wrap geoms ignored,
      source corrections
    source: myotorso_assets.xml lines of the spatial tendon and of the general actuator with the raw values
    function_groups: 'empty: the MJCF has no functional groups'
    mirror_of: the left/right partner
    mtu_length_rest_m: path length at the default pose [m]
    fibre_length_rest_m: rigid-tendon fibre length (spine_model.laws.muscle.rigid_tendon_fibre_kinematics)
      [m]
    normalised_fibre_length_rest: fibre_length_rest_m / optimal_fibre_length_m [-]
    pennation_rest_rad: '0'
    passive_force_rest_N: passive force at rest, activation 0 (spine_model.laws.muscle.muscle_force) [N]
  thoracolumbar_muscle_paths.csv:
    muscle: muscle name
    point_index: 0-based order of the sites in the spatial tendon
    body: spine_model body carrying the point (T1-T12, L1-L5, sacrum; see body_assignment)
    x_m, y_m, z_m: global position in our frame at t = 0 (default pose) [m]
    osim_body: MJCF body of the site
    osim_point_name: MJCF site name
    kind: fixed (every MJCF site is fixed in its body)
    source: myotorso_chain.xml line of the site, myotorso_assets.xml line of its reference in the tendon,
      symmetrisation, body rule
frame:
  method: 'sites composed down the MJCF chain from sacrum (derivation.thoracolumbar_geometry.element_frame,
    pos + quat / euler in rad), then p_ours = s R p + t: the registration of MyoTorso''s thoracic1_s.stl
    onto our T1 (thoracolumbar_provenance.yaml, registration), i.e. exactly the transform of the vertebra
    meshes, CGs and landmarks of thoracolumbar_bodies/landmarks.csv'
  scale: 1.14942498
  rotation_matrix:
  - - 0.999818237
    - -4.47314036e-06
    - 0.0190655048
  - - 5.97754898e-07
    - 0.999999979
    - 0.000203272562
  - - -0.0190655054
    - -0.000203224218
    - 0.999818216
  translation_m:
  - 0.120160302
  - 2.78081521e-07
  - -0.56223768
  site_offset_from_vertebra_vs_mjcf_max_m: 3.62e-16
  site_offset_check: 'for every point on T2-T12, L1-L5 or the sacrum: (point - registered mesh centroid)
    minus s R (MJCF site - MJCF mesh centroid); zero up to round-off, i.e. every site keeps its place
    relative to its vertebra, scaled by s'
  composition_check: 'one-off (not needed to rerun): MuJoCo 4.0.1 mj_forward of the chain (head include
    and scene removed, compiler angle=radian) gives site_xpos within 1e-15 m of this script''s composition
    for all 420 sites of these muscles'
  end_point_to_bone_max:
    iliocostalis:
      max_m: 0.0303
      muscle: IL_L2_r
      point_index: 0
      body: sacrum
    longissimus:
      max_m: 0.0359
      muscle: LTpL_L1_l
      point_index: 0
      body: sacrum
    multifidus:
      max_m: 0.0298
      muscle: MF_m5t.1_l
      point_index: 0
      body: sacrum
  end_point_to_bone_note: 'largest distance of a path end point to the nearest vertex of its body''s registered
    bone mesh (torso points: vertebra or MyoTorso thorax.stl rib cage). The largest values are sacrum
    origins on the ilium / posterior iliac crest, which the sacrum mesh does not contain, and rib-angle
    insertions (coarse rib cage mesh)'
body_assignment:
  sacrum_lumbar: MJCF sacrum -> sacrum (pelvis lumped, as in thoracolumbar_bodies.csv), lumbarN -> LN
  torso: 'MyoTorso''s torso is one rigid body (T1-T12 + rib cage); ours has T1 ... T12 (rib cage lumped
    into the vertebrae). Rule per torso point: (1) the path END point of a muscle whose name names a level
    goes to that level: IL_Rn / LTpT_Rn insert on rib n, and a rib rides on the vertebra of the same number
    (ASSUMPTION: rib n articulates with Tn''s transverse process and with the body of Tn, for ribs 2-9
    also with that of T(n-1); it is lumped into Tn), LTpT_Tn inserts on the transverse process of Tn;
    (2) every other torso point (the via points that lead the path over the back of the rib cage) goes
    to the thoracic vertebra with the nearest vertebral body centre (midpoint of its superior and inferior
    end-plate centres). Applied to the right muscle and copied to its mirror (the centres lie at y = 0)'
  rule_counts:
    mjcf_body: 292
    nearest: 70
    named_level: 58
  named_level_differs_from_nearest:
    IL_R10_r[2]: T10 (nearest T11)
  torso_points_right_muscles:
    IL_R5_r:
    - 2 IL_R5_r_IL_r5_R-P2_0 -> T10 (nearest)
    - 3 IL_R5_r_IL_r5_R-P3 -> T9 (nearest)
    - 4 IL_R5_r_IL_r5_R-P4 -> T8 (nearest)
    - 5 IL_R5_r_IL_r5_R-P5 -> T7 (nearest)
    - 6 IL_R5_r_IL_r5_R-P6 -> T6 (nearest)
    - 7 IL_R5_r_IL_r5_R-P7 -> T5 (named_level)
    IL_R6_r:
    - 2 IL_R6_r_IL_r6_R-P2_0 -> T10 (nearest)
    - 3 IL_R6_r_IL_r6_R-P3 -> T9 (nearest)
    - 4 IL_R6_r_IL_r6_R-P4 -> T8 (nearest)
    - 5 IL_R6_r_IL_r6_R-P5 -> T7 (nearest)
    - 6 IL_R6_r_IL_r6_R-P6 -> T6 (named_level)
    IL_R7_r:
    - 2 IL_R7_r_IL_r7_R-P2_0 -> T10 (nearest)
    - 3 IL_R7_r_IL_r7_R-P3 -> T9 (nearest)
    - 4 IL_R7_r_IL_r7_R-P4 -> T8 (nearest)
    - 5 IL_R7_r_IL_r7_R-P5 -> T7 (named_level)
    IL_R8_r:
    - 2 IL_R8_r_IL_r8_R-P2_0 -> T10 (nearest)
    - 3 IL_R8_r_IL_r8_R-P3 -> T9 (nearest)
    - 4 IL_R8_r_IL_r8_R-P4 -> T8 (named_level)
    IL_R9_r:
    - 2 IL_R9_r_IL_r9_R-P2_0 -> T10 (nearest)
    - 3 IL_R9_r_IL_r9_R-P3 -> T9 (named_level)
    IL_R10_r:
    - 2 IL_R10_r_IL_r10_R-P2_0 -> T10 (named_level)
    IL_R11_r:
    - 2 IL_R11_r_IL_r11_R-P2_0 -> T11 (named_level)
    IL_R12_r:
    - 1 IL_R12_r_IL_r12_R-P2 -> T12 (named_level)
    LTpT_T1_r:
    - 1 LTpT_T1_r_LTpT_t1_R-P2 -> T1 (named_level)
    LTpT_T2_r:
    - 1 LTpT_T2_r_LTpT_t2_R-P2 -> T2 (named_level)
    LTpT_T3_r:
    - 2 LTpT_T3_r_LTpT_t3_R-P2_0 -> T3 (named_level)
    LTpT_T4_r:
    - 2 LTpT_T4_r_LTpT_t4_R-P2_0 -> T4 (named_level)
    LTpT_T5_r:
    - 2 LTpT_T5_r_LTpT_t5_R-P2_0 -> T5 (named_level)
    LTpT_T6_r:
    - 2 LTpT_T6_r_LTpT_t6_R-P3 -> T10 (nearest)
    - 3 LTpT_T6_r_LTpT_t6_R-P2_0 -> T6 (named_level)
    LTpT_T7_r:
    - 2 LTpT_T7_r_LTpT_t7_R-P3 -> T10 (nearest)
    - 3 LTpT_T7_r_LTpT_t7_R-P2_0 -> T7 (named_level)
    LTpT_T8_r:
    - 4 LTpT_T8_r_LTpT_t8_R-P2_1 -> T8 (named_level)
    LTpT_T9_r:
    - 4 LTpT_T9_r_LTpT_t9_R-P2_0 -> T9 (named_level)
    LTpT_T10_r:
    - 4 LTpT_T10_r_LTpT_t10_R-P2_1 -> T10 (named_level)
    LTpT_T11_r:
    - 4 LTpT_T11_r_LTpT_t11_R-P2_1 -> T11 (named_level)
    LTpT_T12_r:
    - 4 LTpT_T12_r_LTpT_t12_R-P2_1 -> T12 (named_level)
    LTpT_R4_r:
    - 2 LTpT_R4_r_LTpT_r4_R-P2_0 -> T10 (nearest)
    - 3 LTpT_R4_r_LTpT_r4_R-P3 -> T9 (nearest)
    - 4 LTpT_R4_r_LTpT_r4_R-P4 -> T8 (nearest)
    - 5 LTpT_R4_r_LTpT_r4_R-P5 -> T7 (nearest)
    - 6 LTpT_R4_r_LTpT_r4_R-P6 -> T4 (named_level)
    LTpT_R5_r:
    - 2 LTpT_R5_r_LTpT_r5_R-P2_0 -> T10 (nearest)
    - 3 LTpT_R5_r_LTpT_r5_R-P3 -> T9 (nearest)
    - 4 LTpT_R5_r_LTpT_r5_R-P4 -> T8 (nearest)
    - 5 LTpT_R5_r_LTpT_r5_R-P5 -> T7 (nearest)
    - 6 LTpT_R5_r_LTpT_r5_R-P6 -> T5 (named_level)
    LTpT_R6_r:
    - 3 LTpT_R6_r_LTpT_r6_R-P2_1 -> T10 (nearest)
    - 4 LTpT_R6_r_LTpT_r6_R-P3 -> T9 (nearest)
    - 5 LTpT_R6_r_LTpT_r6_R-P4 -> T8 (nearest)
    - 6 LTpT_R6_r_LTpT_r6_R-P5 -> T7 (nearest)
    - 7 LTpT_R6_r_LTpT_r6_R-P6 -> T6 (named_level)
    LTpT_R7_r:
    - 4 LTpT_R7_r_LTpT_r7_R-P2_2 -> T10 (nearest)
    - 5 LTpT_R7_r_LTpT_r7_R-P3 -> T9 (nearest)
    - 6 LTpT_R7_r_LTpT_r7_R-P4 -> T8 (nearest)
    - 7 LTpT_R7_r_LTpT_r7_R-P5 -> T7 (named_level)
    LTpT_R8_r:
    - 4 LTpT_R8_r_LTpT_r8_R-P2_2 -> T10 (nearest)
    - 5 LTpT_R8_r_LTpT_r8_R-P3 -> T9 (nearest)
    - 6 LTpT_R8_r_LTpT_r8_R-P4 -> T8 (named_level)
    LTpT_R9_r:
    - 4 LTpT_R9_r_LTpT_r9_R-P2_2 -> T10 (nearest)
    - 5 LTpT_R9_r_LTpT_r9_R-P3 -> T9 (named_level)
    LTpT_R10_r:
    - 4 LTpT_R10_r_LTpT_r10_R-P2_2 -> T10 (named_level)
    LTpT_R11_r:
    - 4 LTpT_R11_r_LTpT_r11_R-P2_0 -> T11 (named_level)
    LTpT_R12_r:
    - 4 LTpT_R12_r_LTpT_r12_R-P2_2 -> T12 (named_level)
  via_points: consecutive points on the same body are kept (their segment is internal, constant length);
    via points on intermediate thoracic vertebrae load those vertebrae (spine_model.laws.muscle_paths)
  excluded_rule: a muscle with all points on one body after the assignment is excluded (none here)
wrapping:
  treatment: 'wrap geoms of the spatial tendons ignored, their sites kept: straight segments between sites
    (as derivation/muscles.py for OpenSim paths); side sites are not path points'
  wrap_geoms:
    back_cylinder_s:
      n_muscles: 14
      muscles:
      - IL_L1_r
      - IL_L1_l
      - IL_R5_r
      - IL_R6_r
      - IL_R5_l
      - IL_R6_l
      - LTpT_R12_r
      - LTpT_R12_r
      - LTpT_R12_r
      - LTpT_R12_l
      - LTpT_R12_l
      - LTpT_R12_l
      - LTpL_L1_r
      - LTpL_L1_l
    back_cylinder_l:
      n_muscles: 6
      muscles:
      - IL_L2_r
      - IL_L3_r
      - IL_L4_r
      - IL_L2_l
      - IL_L3_l
      - IL_L4_l
    Chest_r_ellipsoid:
      n_muscles: 5
      muscles:
      - LTpT_T1_r
      - LTpT_T2_r
      - LTpT_T3_r
      - LTpT_T4_r
      - LTpT_T5_r
    Chest_l_ellipsoid:
      n_muscles: 5
      muscles:
      - LTpT_T1_l
      - LTpT_T2_l
      - LTpT_T3_l
      - LTpT_T4_l
      - LTpT_T5_l
  default_pose_effect: 'one-off (not needed to rerun): MuJoCo 4.0.1 actuator_length at qpos0 minus the
    straight site path: 0.95-1.19 mm for LTpT_T1-T3 (Chest_r/l_ellipsoid, a sphere), 0.33 mm LTpT_T4,
    0.18 mm IL_L2, <= 0.01 mm for the others (wrapping inactive or tangent at rest). In large motions
    the straight path may cut through the rib cage / back surfaces where MyoTorso''s wraps would deflect
    it (not modelled)'
parameters:
  mujoco_muscle: gainprm = [range0, range1, force, scale, lmin, lmax, vmax, fpmax, fvmax]; MuJoCo normalises
    the actuator (tendon) length L as l~ = range0 + (L - LR0) / L0 with lengthrange [LR0, LR1] and L0
    = (LR1 - LR0) / (range1 - range0), i.e. a rigid-tendon MTU with optimal fibre length L0 and tendon
    length LT = LR0 - range0 L0 (l~ = (L - LT) / L0). F0 = force when force > 0 (all 126 here; the class
    default force -1 / scale 200 is overridden by every actuator, so F0 = scale / acc0 is never used)
  scaling: 'lengths (path, L0, LT) x s = 1/0.87 (the registration scale): every MyoTorso vertebra mesh
    is a HYOID tlspine shell scaled by 0.87 (thoracolumbar_provenance.yaml), so scaling all lengths together
    keeps every pose''s normalised fibre length (and the force-length state) as in the source. F0 is not
    scaled (a geometrically similar muscle would have F0 x s^2 = 1.321; not applied, as the masses of
    thoracolumbar_bodies.csv are not scaled)'
  finding: 'the formula values are mostly NOT physical fibre / tendon lengths (the conversion appears
    to have fitted range, F0 and fpmax per muscle and side, MyoConverter-style; the source does not document
    it): 82 of 126 sides give LT < 0 (down to -1.757 m, MF_m2t.1_r with L0 = 1.8478 m), left and right
    L0 differ up to x15.64 (MF_m5t.3) although the site geometry is symmetric (default-pose lengths of
    the two sides within 0.32 mm), and 14 sides have a default-pose length outside their lengthrange (e.g.
    LTpT_T1, whose lumbar1-torso attachment is rigid in MyoTorso)'
  source_diagnostics:
    n_sides_LT_negative: 82
    n_sides_rest_outside_lengthrange: 14
    sides_rest_outside_lengthrange:
    - LTpT_T1_r
    - LTpT_T1_l
    - MF_m1s_r
    - MF_m1t.1_r
    - MF_m1t.2_r
    - MF_m1.laminar_r
    - MF_m2.laminar_r
    - MF_m5.laminar_r
    - MF_m1s_l
    - MF_m1t.1_l
    - MF_m1t.2_l
    - MF_m1.laminar_l
    - MF_m2.laminar_l
    - MF_m5.laminar_l
    most_negative_LT:
      muscle: MF_m2t.1_r
      LT_m: -1.757
      L0_m: 1.8478
    largest_left_right_L0_ratio:
      pair: MF_m5t.3
      ratio: 15.64
    largest_left_right_lengthrange_difference_m:
      pair: MF_m5t.3
      value: 0.008386
    largest_left_right_rest_length_difference_m:
      pair: MF_m2t.3
      value: 0.000316
    tendon_fraction_LT_over_rest_mtu_of_source_class_pairs:
      iliocostalis:
        IL_L1: 0.48
        IL_L2: 0.245
        IL_L3: 0.147
      longissimus:
        LTpT_T12: 0.304
        LTpT_R5: 0.624
        LTpT_R6: 0.654
        LTpT_R7: 0.302
        LTpT_R12: 0.7
      multifidus:
        MF_m5t.1: 0.493
  rule: 'per pair: class ''source'' if both sides have LT >= 0 and their default-pose length inside the
    lengthrange, and L0 and L0 + LT agree within x1.25: L0, LT = pair means x s. Otherwise class ''fallback''
    (ASSUMPTION): LT = 0 (all-fibre MTU) and L0 = rest MTU length / l~0, l~0 = the source''s default-pose
    normalised length range0 + (L_rest - LR0) / L0 (pair mean over the sides with L_rest inside the lengthrange;
    1 if neither). The fallback keeps the source''s resting force-length state (the well-determined part
    of the fit) but not its excursion scaling: L0 becomes the whole MTU length'
  pennation: 0 for all (MuJoCo has no pennation)
  not_used:
    dynprm_tau_act_deact_s:
    - - 0.015
      - 0.05
    dynprm_note: MuJoCo muscle activation time constants (the Millard/Thelen form of spine_model.laws.muscle.activation_derivative);
      recorded only, the musculature uses its own defaults
    curve_lmin_lmax_vmax_fvmax:
      lmin:
      - 0.0
      lmax:
      - 2.0
      vmax:
      - 10.0
      fvmax:
      - 1.4
    fpmax_range:
    - 0.243619
    - 4.94697
    curve_note: MuJoCo's force-length / passive / force-velocity curves (lmin, lmax, vmax [L0/s], fpmax
      = passive force at lmax / F0, fvmax) are replaced by spine_model.laws.muscle's Millard 2012 curves
      (vmax 10 L0/s in both)
  per_pair:
    IL_L1:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1146
        force_N: 65.7306
        range:
        - 0.189409
        - 1.53429
        lengthrange_m:
        - 0.102597
        - 0.243125
        L0_formula_m: 0.104491
        LT_formula_m: 0.082805
        rest_length_source_m: 0.177312
        rest_lnorm_source: 0.9044
        rest_inside_lengthrange: true
      l:
        line: 1150
        force_N: 56.813
        range:
        - 0.155737
        - 1.58162
        lengthrange_m:
        - 0.102601
        - 0.243132
        L0_formula_m: 0.098557
        LT_formula_m: 0.087252
        rest_length_source_m: 0.177312
        rest_lnorm_source: 0.9138
        rest_inside_lengthrange: true
      ours:
        F0_N: 61.2718
        L0_m: 0.1166943
        LT_m: 0.0977341
        rest_lnorm: 0.909
    IL_L2:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1147
        force_N: 90.2161
        range:
        - 0.236857
        - 1.62287
        lengthrange_m:
        - 0.0566024
        - 0.200874
        L0_formula_m: 0.104091
        LT_formula_m: 0.031948
        rest_length_source_m: 0.135437
        rest_lnorm_source: 0.9942
        rest_inside_lengthrange: true
      l:
        line: 1151
        force_N: 77.4676
        range:
        - 0.223518
        - 1.67398
        lengthrange_m:
        - 0.0566043
        - 0.200884
        L0_formula_m: 0.099472
        LT_formula_m: 0.034371
        rest_length_source_m: 0.135437
        rest_lnorm_source: 1.016
        rest_inside_lengthrange: true
      ours:
        F0_N: 83.84185
        L0_m: 0.11699
        LT_m: 0.038114
        rest_lnorm: 1.0049
    IL_L3:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1148
        force_N: 86.466
        range:
        - 0.273115
        - 1.61285
        lengthrange_m:
        - 0.0293513
        - 0.156583
        L0_formula_m: 0.094968
        LT_formula_m: 0.003414
        rest_length_source_m: 0.09991
        rest_lnorm_source: 1.0161
        rest_inside_lengthrange: true
      l:
        line: 1152
        force_N: 98.0163
        range:
        - 0.0423396
        - 1.61579
        lengthrange_m:
        - 0.0293517
        - 0.156593
        L0_formula_m: 0.080868
        LT_formula_m: 0.025928
        rest_length_source_m: 0.09991
        rest_lnorm_source: 0.9149
        rest_inside_lengthrange: true
      ours:
        F0_N: 92.24115
        L0_m: 0.1010549
        LT_m: 0.0168632
        rest_lnorm: 0.9695
    IL_L4:
      class: fallback
      why: 'r: LT -0.0091 m < 0; l: LT -0.0101 m < 0'
      r:
        line: 1149
        force_N: 88.3413
        range:
        - 0.307286
        - 1.5168
        lengthrange_m:
        - 0.0161509
        - 0.115396
        L0_formula_m: 0.082054
        LT_formula_m: -0.009063
        rest_length_source_m: 0.082905
        rest_lnorm_source: 1.1208
        rest_inside_lengthrange: true
      l:
        line: 1153
        force_N: 91.9262
        range:
        - 0.325246
        - 1.5544
        lengthrange_m:
        - 0.0161538
        - 0.115404
        L0_formula_m: 0.080747
        LT_formula_m: -0.010109
        rest_length_source_m: 0.082905
        rest_lnorm_source: 1.1519
        rest_inside_lengthrange: true
      ours:
        F0_N: 90.13375
        L0_m: 0.0838572
        LT_m: 0.0
        rest_lnorm: 1.1364
    IL_R5:
      class: fallback
      why: 'r: LT -0.6737 m < 0; l: LT -0.4294 m < 0'
      r:
        line: 1154
        force_N: 11.0857
        range:
        - 0.955124
        - 1.14662
        lengthrange_m:
        - 0.283391
        - 0.475287
        L0_formula_m: 1.002089
        LT_formula_m: -0.673728
        rest_length_source_m: 0.386883
        rest_lnorm_source: 1.0584
        rest_inside_lengthrange: true
      l:
        line: 1162
        force_N: 11.2601
        range:
        - 0.855657
        - 1.08602
        lengthrange_m:
        - 0.283389
        - 0.475294
        L0_formula_m: 0.833055
        LT_formula_m: -0.42942
        rest_length_source_m: 0.386883
        rest_lnorm_source: 0.9799
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.1729
        L0_m: 0.4363387
        LT_m: 0.0
        rest_lnorm: 1.0191
    IL_R6:
      class: fallback
      why: 'r: LT -0.0245 m < 0; l: LT -0.2104 m < 0'
      r:
        line: 1155
        force_N: 14.929
        range:
        - 0.835507
        - 1.39108
        lengthrange_m:
        - 0.254348
        - 0.439799
        L0_formula_m: 0.333801
        LT_formula_m: -0.024545
        rest_length_source_m: 0.347107
        rest_lnorm_source: 1.1134
        rest_inside_lengthrange: true
      l:
        line: 1163
        force_N: 14.3679
        range:
        - 0.823986
        - 1.15284
        lengthrange_m:
        - 0.254329
        - 0.439809
        L0_formula_m: 0.564019
        LT_formula_m: -0.210415
        rest_length_source_m: 0.347107
        rest_lnorm_source: 0.9885
        rest_inside_lengthrange: true
      ours:
        F0_N: 14.64845
        L0_m: 0.3796359
        LT_m: 0.0
        rest_lnorm: 1.0509
    IL_R7:
      class: fallback
      why: 'l: LT -0.0610 m < 0'
      r:
        line: 1156
        force_N: 18.9427
        range:
        - 0.856396
        - 1.51022
        lengthrange_m:
        - 0.255798
        - 0.411005
        L0_formula_m: 0.237383
        LT_formula_m: 0.052504
        rest_length_source_m: 0.321531
        rest_lnorm_source: 1.1333
        rest_inside_lengthrange: true
      l:
        line: 1164
        force_N: 18.8447
        range:
        - 0.900255
        - 1.34142
        lengthrange_m:
        - 0.255779
        - 0.411016
        L0_formula_m: 0.35188
        LT_formula_m: -0.061002
        rest_length_source_m: 0.321531
        rest_lnorm_source: 1.0871
        rest_inside_lengthrange: true
      ours:
        F0_N: 18.8937
        L0_m: 0.3328887
        LT_m: 0.0
        rest_lnorm: 1.1102
    IL_R8:
      class: fallback
      why: 'r: LT -0.0941 m < 0; l: LT -0.1357 m < 0'
      r:
        line: 1157
        force_N: 16.6349
        range:
        - 0.844217
        - 1.3118
        lengthrange_m:
        - 0.213797
        - 0.384311
        L0_formula_m: 0.364671
        LT_formula_m: -0.094065
        rest_length_source_m: 0.285992
        rest_lnorm_source: 1.0422
        rest_inside_lengthrange: true
      l:
        line: 1165
        force_N: 16.5702
        range:
        - 0.88732
        - 1.3203
        lengthrange_m:
        - 0.213778
        - 0.384321
        L0_formula_m: 0.393882
        LT_formula_m: -0.135721
        rest_length_source_m: 0.285992
        rest_lnorm_source: 1.0707
        rest_inside_lengthrange: true
      ours:
        F0_N: 16.60255
        L0_m: 0.3111687
        LT_m: 0.0
        rest_lnorm: 1.0564
    IL_R9:
      class: fallback
      why: 'r: LT -0.2064 m < 0; l: LT -0.1510 m < 0'
      r:
        line: 1158
        force_N: 24.0558
        range:
        - 0.921723
        - 1.31353
        lengthrange_m:
        - 0.182344
        - 0.347588
        L0_formula_m: 0.421748
        LT_formula_m: -0.206391
        rest_length_source_m: 0.250654
        rest_lnorm_source: 1.0837
        rest_inside_lengthrange: true
      l:
        line: 1166
        force_N: 24.1002
        range:
        - 0.876826
        - 1.31149
        lengthrange_m:
        - 0.18234
        - 0.347598
        L0_formula_m: 0.380197
        LT_formula_m: -0.151027
        rest_length_source_m: 0.250654
        rest_lnorm_source: 1.0565
        rest_inside_lengthrange: true
      ours:
        F0_N: 24.078
        L0_m: 0.2692351
        LT_m: 0.0
        rest_lnorm: 1.0701
    IL_R10:
      class: fallback
      why: 'r: LT -0.0265 m < 0; l: LT -0.2026 m < 0'
      r:
        line: 1159
        force_N: 47.8811
        range:
        - 0.804923
        - 1.60143
        lengthrange_m:
        - 0.144531
        - 0.313738
        L0_formula_m: 0.212436
        LT_formula_m: -0.026464
        rest_length_source_m: 0.216394
        rest_lnorm_source: 1.1432
        rest_inside_lengthrange: true
      l:
        line: 1167
        force_N: 47.7693
        range:
        - 0.790665
        - 1.17616
        lengthrange_m:
        - 0.144519
        - 0.313748
        L0_formula_m: 0.438991
        LT_formula_m: -0.202576
        rest_length_source_m: 0.216394
        rest_lnorm_source: 0.9544
        rest_inside_lengthrange: true
      ours:
        F0_N: 47.8252
        L0_m: 0.2371561
        LT_m: 0.0
        rest_lnorm: 1.0488
    IL_R11:
      class: fallback
      why: 'r: LT -0.2121 m < 0; l: LT -0.1789 m < 0'
      r:
        line: 1160
        force_N: 58.435
        range:
        - 0.806705
        - 1.23289
        lengthrange_m:
        - 0.111934
        - 0.283099
        L0_formula_m: 0.401621
        LT_formula_m: -0.212056
        rest_length_source_m: 0.186046
        rest_lnorm_source: 0.9912
        rest_inside_lengthrange: true
      l:
        line: 1168
        force_N: 58.3066
        range:
        - 0.792543
        - 1.2591
        lengthrange_m:
        - 0.111918
        - 0.283108
        L0_formula_m: 0.366922
        LT_formula_m: -0.178883
        rest_length_source_m: 0.186046
        rest_lnorm_source: 0.9946
        rest_inside_lengthrange: true
      ours:
        F0_N: 58.3708
        L0_m: 0.2153743
        LT_m: 0.0
        rest_lnorm: 0.9929
    IL_R12:
      class: fallback
      why: 'r: LT -0.1284 m < 0; l: LT -0.0861 m < 0'
      r:
        line: 1161
        force_N: 69.8041
        range:
        - 0.715544
        - 1.23361
        lengthrange_m:
        - 0.0785257
        - 0.228352
        L0_formula_m: 0.289203
        LT_formula_m: -0.128412
        rest_length_source_m: 0.150546
        rest_lnorm_source: 0.9646
        rest_inside_lengthrange: true
      l:
        line: 1169
        force_N: 68.3402
        range:
        - 0.724036
        - 1.3831
        lengthrange_m:
        - 0.0785141
        - 0.228362
        L0_formula_m: 0.227365
        LT_formula_m: -0.086106
        rest_length_source_m: 0.150546
        rest_lnorm_source: 1.0408
        rest_inside_lengthrange: true
      ours:
        F0_N: 69.07215
        L0_m: 0.1725734
        LT_m: 0.0
        rest_lnorm: 1.0027
    LTpT_T1:
      class: fallback
      why: 'r: resting length 0.3386 m outside lengthrange [0.318054, 0.328054]; l: resting length 0.3386
        m outside lengthrange [0.318054, 0.328054]'
      r:
        line: 1170
        force_N: 9.48221
        range:
        - 0.752499
        - 1.88921
        lengthrange_m:
        - 0.318054
        - 0.328054
        L0_formula_m: 0.008797
        LT_formula_m: 0.311434
        rest_length_source_m: 0.33863
        rest_lnorm_source: 3.0914
        rest_inside_lengthrange: false
      l:
        line: 1191
        force_N: 6.5
        range:
        - 0.924075
        - 1.99
        lengthrange_m:
        - 0.318054
        - 0.328054
        L0_formula_m: 0.009382
        LT_formula_m: 0.309385
        rest_length_source_m: 0.33863
        rest_lnorm_source: 3.1173
        rest_inside_lengthrange: false
      ours:
        F0_N: 7.991105
        L0_m: 0.3892298
        LT_m: 0.0
        rest_lnorm: 1.0
    LTpT_T2:
      class: fallback
      why: r/l disagree (L0 x1.98, L0+LT x1.02)
      r:
        line: 1171
        force_N: 25.4966
        range:
        - 0.882393
        - 1.07053
        lengthrange_m:
        - 0.33244
        - 0.349677
        L0_formula_m: 0.091619
        LT_formula_m: 0.251596
        rest_length_source_m: 0.342939
        rest_lnorm_source: 0.997
        rest_inside_lengthrange: true
      l:
        line: 1192
        force_N: 26.1143
        range:
        - 0.910935
        - 1.28437
        lengthrange_m:
        - 0.33244
        - 0.349677
        L0_formula_m: 0.046158
        LT_formula_m: 0.290393
        rest_length_source_m: 0.342939
        rest_lnorm_source: 1.1384
        rest_inside_lengthrange: true
      ours:
        F0_N: 25.80545
        L0_m: 0.3691935
        LT_m: 0.0
        rest_lnorm: 1.0677
    LTpT_T3:
      class: fallback
      why: r/l disagree (L0 x1.41, L0+LT x1.01)
      r:
        line: 1172
        force_N: 26.2439
        range:
        - 0.932603
        - 1.37394
        lengthrange_m:
        - 0.330923
        - 0.366604
        L0_formula_m: 0.080848
        LT_formula_m: 0.255524
        rest_length_source_m: 0.343967
        rest_lnorm_source: 1.0939
        rest_inside_lengthrange: true
      l:
        line: 1193
        force_N: 26.5129
        range:
        - 0.979894
        - 1.292
        lengthrange_m:
        - 0.330923
        - 0.366604
        L0_formula_m: 0.114323
        LT_formula_m: 0.218898
        rest_length_source_m: 0.343967
        rest_lnorm_source: 1.094
        rest_inside_lengthrange: true
      ours:
        F0_N: 26.3784
        L0_m: 0.3614032
        LT_m: 0.0
        rest_lnorm: 1.094
    LTpT_T4:
      class: fallback
      why: r/l disagree (L0 x4.68, L0+LT x1.04)
      r:
        line: 1173
        force_N: 10.4017
        range:
        - 0.757189
        - 1.5168
        lengthrange_m:
        - 0.327279
        - 0.379933
        L0_formula_m: 0.069317
        LT_formula_m: 0.274793
        rest_length_source_m: 0.335147
        rest_lnorm_source: 0.8707
        rest_inside_lengthrange: true
      l:
        line: 1194
        force_N: 10.1303
        range:
        - 0.905909
        - 1.06813
        lengthrange_m:
        - 0.327279
        - 0.379933
        L0_formula_m: 0.324582
        LT_formula_m: 0.033237
        rest_length_source_m: 0.335147
        rest_lnorm_source: 0.9301
        rest_inside_lengthrange: true
      ours:
        F0_N: 10.266
        L0_m: 0.4278278
        LT_m: 0.0
        rest_lnorm: 0.9004
    LTpT_T5:
      class: fallback
      why: 'r: LT -0.3155 m < 0'
      r:
        line: 1174
        force_N: 10.1097
        range:
        - 0.95988
        - 1.0384
        lengthrange_m:
        - 0.308321
        - 0.359351
        L0_formula_m: 0.649898
        LT_formula_m: -0.315503
        rest_length_source_m: 0.31545
        rest_lnorm_source: 0.9708
        rest_inside_lengthrange: true
      l:
        line: 1195
        force_N: 10.1497
        range:
        - 0.815665
        - 1.10239
        lengthrange_m:
        - 0.308321
        - 0.359351
        L0_formula_m: 0.177975
        LT_formula_m: 0.163153
        rest_length_source_m: 0.31545
        rest_lnorm_source: 0.8557
        rest_inside_lengthrange: true
      ours:
        F0_N: 10.1297
        L0_m: 0.3970131
        LT_m: 0.0
        rest_lnorm: 0.9133
    LTpT_T6:
      class: fallback
      why: 'l: LT -0.0074 m < 0'
      r:
        line: 1175
        force_N: 15.2908
        range:
        - 0.790324
        - 1.22718
        lengthrange_m:
        - 0.301097
        - 0.367009
        L0_formula_m: 0.150878
        LT_formula_m: 0.181854
        rest_length_source_m: 0.303994
        rest_lnorm_source: 0.8095
        rest_inside_lengthrange: true
      l:
        line: 1196
        force_N: 15.2066
        range:
        - 0.880836
        - 1.06904
        lengthrange_m:
        - 0.301098
        - 0.367008
        L0_formula_m: 0.350205
        LT_formula_m: -0.007375
        rest_length_source_m: 0.303994
        rest_lnorm_source: 0.8891
        rest_inside_lengthrange: true
      ours:
        F0_N: 15.2487
        L0_m: 0.4114119
        LT_m: 0.0
        rest_lnorm: 0.8493
    LTpT_T7:
      class: fallback
      why: r/l disagree (L0 x2.06, L0+LT x1.01)
      r:
        line: 1176
        force_N: 18.3383
        range:
        - 0.892819
        - 1.21685
        lengthrange_m:
        - 0.286683
        - 0.384494
        L0_formula_m: 0.301857
        LT_formula_m: 0.017179
        rest_length_source_m: 0.305005
        rest_lnorm_source: 0.9535
        rest_inside_lengthrange: true
      l:
        line: 1197
        force_N: 18.7524
        range:
        - 0.74964
        - 1.41723
        lengthrange_m:
        - 0.286683
        - 0.384495
        L0_formula_m: 0.146515
        LT_formula_m: 0.176849
        rest_length_source_m: 0.305005
        rest_lnorm_source: 0.8747
        rest_inside_lengthrange: true
      ours:
        F0_N: 18.54535
        L0_m: 0.3835234
        LT_m: 0.0
        rest_lnorm: 0.9141
    LTpT_T8:
      class: fallback
      why: 'l: LT -0.1805 m < 0'
      r:
        line: 1177
        force_N: 29.2237
        range:
        - 0.761975
        - 1.39297
        lengthrange_m:
        - 0.268023
        - 0.388686
        L0_formula_m: 0.191227
        LT_formula_m: 0.122313
        rest_length_source_m: 0.286758
        rest_lnorm_source: 0.8599
        rest_inside_lengthrange: true
      l:
        line: 1198
        force_N: 30.0166
        range:
        - 0.82074
        - 1.04154
        lengthrange_m:
        - 0.268022
        - 0.388687
        L0_formula_m: 0.54649
        LT_formula_m: -0.180504
        rest_length_source_m: 0.286758
        rest_lnorm_source: 0.855
        rest_inside_lengthrange: true
      ours:
        F0_N: 29.62015
        L0_m: 0.3843876
        LT_m: 0.0
        rest_lnorm: 0.8575
    LTpT_T9:
      class: fallback
      why: 'l: LT -0.1268 m < 0'
      r:
        line: 1178
        force_N: 35.7769
        range:
        - 0.787065
        - 1.50067
        lengthrange_m:
        - 0.275488
        - 0.402934
        L0_formula_m: 0.178595
        LT_formula_m: 0.134922
        rest_length_source_m: 0.295117
        rest_lnorm_source: 0.897
        rest_inside_lengthrange: true
      l:
        line: 1199
        force_N: 35.2808
        range:
        - 0.790888
        - 1.04143
        lengthrange_m:
        - 0.275488
        - 0.402934
        L0_formula_m: 0.508681
        LT_formula_m: -0.126822
        rest_length_source_m: 0.295117
        rest_lnorm_source: 0.8295
        rest_inside_lengthrange: true
      ours:
        F0_N: 35.52885
        L0_m: 0.3929626
        LT_m: 0.0
        rest_lnorm: 0.8632
    LTpT_T10:
      class: fallback
      why: 'r: LT -0.1386 m < 0'
      r:
        line: 1179
        force_N: 41.9869
        range:
        - 0.997309
        - 1.37585
        lengthrange_m:
        - 0.233459
        - 0.374687
        L0_formula_m: 0.373085
        LT_formula_m: -0.138622
        rest_length_source_m: 0.266621
        rest_lnorm_source: 1.0862
        rest_inside_lengthrange: true
      l:
        line: 1200
        force_N: 43.1199
        range:
        - 0.829667
        - 1.81446
        lengthrange_m:
        - 0.233459
        - 0.374687
        L0_formula_m: 0.143409
        LT_formula_m: 0.114477
        rest_length_source_m: 0.266621
        rest_lnorm_source: 1.0609
        rest_inside_lengthrange: true
      ours:
        F0_N: 42.5534
        L0_m: 0.2854645
        LT_m: 0.0
        rest_lnorm: 1.0736
    LTpT_T11:
      class: fallback
      why: 'r: LT -0.0538 m < 0; l: LT -0.0818 m < 0'
      r:
        line: 1180
        force_N: 40.9276
        range:
        - 0.81064
        - 1.2169
        lengthrange_m:
        - 0.210333
        - 0.34272
        L0_formula_m: 0.325868
        LT_formula_m: -0.053828
        rest_length_source_m: 0.229716
        rest_lnorm_source: 0.8701
        rest_inside_lengthrange: true
      l:
        line: 1201
        force_N: 40.4352
        range:
        - 0.84377
        - 1.22618
        lengthrange_m:
        - 0.210333
        - 0.34272
        L0_formula_m: 0.346191
        LT_formula_m: -0.081773
        rest_length_source_m: 0.229716
        rest_lnorm_source: 0.8998
        rest_inside_lengthrange: true
      ours:
        F0_N: 40.6814
        L0_m: 0.298372
        LT_m: 0.0
        rest_lnorm: 0.8849
    LTpT_T12:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1181
        force_N: 34.0799
        range:
        - 0.629309
        - 1.3939
        lengthrange_m:
        - 0.161793
        - 0.295079
        L0_formula_m: 0.174323
        LT_formula_m: 0.05209
        rest_length_source_m: 0.179626
        rest_lnorm_source: 0.7316
        rest_inside_lengthrange: true
      l:
        line: 1202
        force_N: 34.1464
        range:
        - 0.626345
        - 1.42353
        lengthrange_m:
        - 0.161793
        - 0.295079
        L0_formula_m: 0.167196
        LT_formula_m: 0.057071
        rest_length_source_m: 0.179626
        rest_lnorm_source: 0.733
        rest_inside_lengthrange: true
      ours:
        F0_N: 34.11315
        L0_m: 0.1962753
        LT_m: 0.0627359
        rest_lnorm: 0.7323
    LTpT_R4:
      class: fallback
      why: r/l disagree (L0 x1.44, L0+LT x1.00)
      r:
        line: 1182
        force_N: 10.9379
        range:
        - 0.719405
        - 1.53847
        lengthrange_m:
        - 0.322289
        - 0.377914
        L0_formula_m: 0.067913
        LT_formula_m: 0.273432
        rest_length_source_m: 0.330258
        rest_lnorm_source: 0.8367
        rest_inside_lengthrange: true
      l:
        line: 1203
        force_N: 10.7235
        range:
        - 0.817208
        - 1.38719
        lengthrange_m:
        - 0.322289
        - 0.377914
        L0_formula_m: 0.097591
        LT_formula_m: 0.242537
        rest_length_source_m: 0.330258
        rest_lnorm_source: 0.8989
        rest_inside_lengthrange: true
      ours:
        F0_N: 10.8307
        L0_m: 0.4374326
        LT_m: 0.0
        rest_lnorm: 0.8678
    LTpT_R5:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1183
        force_N: 11.125
        range:
        - 0.841477
        - 1.33057
        lengthrange_m:
        - 0.29999
        - 0.358085
        L0_formula_m: 0.118781
        LT_formula_m: 0.200038
        rest_length_source_m: 0.30878
        rest_lnorm_source: 0.9155
        rest_inside_lengthrange: true
      l:
        line: 1204
        force_N: 11.2204
        range:
        - 0.93079
        - 1.4015
        lengthrange_m:
        - 0.299989
        - 0.358086
        L0_formula_m: 0.123424
        LT_formula_m: 0.185107
        rest_length_source_m: 0.30878
        rest_lnorm_source: 1.002
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.1727
        L0_m: 0.1391984
        LT_m: 0.2213479
        rest_lnorm: 0.9596
    LTpT_R6:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1184
        force_N: 17.4549
        range:
        - 0.963877
        - 1.69345
        lengthrange_m:
        - 0.297274
        - 0.366819
        L0_formula_m: 0.095323
        LT_formula_m: 0.205394
        rest_length_source_m: 0.300766
        rest_lnorm_source: 1.0005
        rest_inside_lengthrange: true
      l:
        line: 1205
        force_N: 17.1541
        range:
        - 0.930001
        - 1.52203
        lengthrange_m:
        - 0.297275
        - 0.366819
        L0_formula_m: 0.117467
        LT_formula_m: 0.18803
        rest_length_source_m: 0.300766
        rest_lnorm_source: 0.9597
        rest_inside_lengthrange: true
      ours:
        F0_N: 17.3045
        L0_m: 0.1222931
        LT_m: 0.2261062
        rest_lnorm: 0.978
    LTpT_R7:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1185
        force_N: 20.19
        range:
        - 0.860691
        - 1.37129
        lengthrange_m:
        - 0.288527
        - 0.403077
        L0_formula_m: 0.224344
        LT_formula_m: 0.095436
        rest_length_source_m: 0.305206
        rest_lnorm_source: 0.935
        rest_inside_lengthrange: true
      l:
        line: 1206
        force_N: 20.447
        range:
        - 0.930397
        - 1.46419
        lengthrange_m:
        - 0.288526
        - 0.403077
        L0_formula_m: 0.214598
        LT_formula_m: 0.088865
        rest_length_source_m: 0.305206
        rest_lnorm_source: 1.0081
        rest_inside_lengthrange: true
      ours:
        F0_N: 20.3185
        L0_m: 0.2522657
        LT_m: 0.1059197
        rest_lnorm: 0.9708
    LTpT_R8:
      class: fallback
      why: 'l: LT -0.0515 m < 0'
      r:
        line: 1186
        force_N: 32.5102
        range:
        - 0.78775
        - 1.76464
        lengthrange_m:
        - 0.263948
        - 0.391365
        L0_formula_m: 0.130431
        LT_formula_m: 0.161201
        rest_length_source_m: 0.285838
        rest_lnorm_source: 0.9556
        rest_inside_lengthrange: true
      l:
        line: 1207
        force_N: 32.3409
        range:
        - 0.966273
        - 1.35653
        lengthrange_m:
        - 0.263951
        - 0.391364
        L0_formula_m: 0.326485
        LT_formula_m: -0.051523
        rest_length_source_m: 0.285838
        rest_lnorm_source: 1.0333
        rest_inside_lengthrange: true
      ours:
        F0_N: 32.42555
        L0_m: 0.3303848
        LT_m: 0.0
        rest_lnorm: 0.9944
    LTpT_R9:
      class: fallback
      why: 'r: LT -0.0010 m < 0; l: LT -0.0278 m < 0'
      r:
        line: 1187
        force_N: 36.7624
        range:
        - 0.774125
        - 1.20048
        lengthrange_m:
        - 0.254094
        - 0.394584
        L0_formula_m: 0.329514
        LT_formula_m: -0.000991
        rest_length_source_m: 0.281887
        rest_lnorm_source: 0.8585
        rest_inside_lengthrange: true
      l:
        line: 1208
        force_N: 36.4951
        range:
        - 0.806697
        - 1.20867
        lengthrange_m:
        - 0.254094
        - 0.394584
        L0_formula_m: 0.349501
        LT_formula_m: -0.027847
        rest_length_source_m: 0.281887
        rest_lnorm_source: 0.8862
        rest_inside_lengthrange: true
      ours:
        F0_N: 36.62875
        L0_m: 0.371422
        LT_m: 0.0
        rest_lnorm: 0.8723
    LTpT_R10:
      class: fallback
      why: 'r: LT -0.1636 m < 0'
      r:
        line: 1188
        force_N: 41.1614
        range:
        - 0.904003
        - 1.24046
        lengthrange_m:
        - 0.224261
        - 0.368627
        L0_formula_m: 0.429077
        LT_formula_m: -0.163626
        rest_length_source_m: 0.254833
        rest_lnorm_source: 0.9753
        rest_inside_lengthrange: true
      l:
        line: 1209
        force_N: 43.1713
        range:
        - 0.794391
        - 1.84473
        lengthrange_m:
        - 0.224262
        - 0.368627
        L0_formula_m: 0.137446
        LT_formula_m: 0.115076
        rest_length_source_m: 0.254833
        rest_lnorm_source: 1.0168
        rest_inside_lengthrange: true
      ours:
        F0_N: 42.16635
        L0_m: 0.294078
        LT_m: 0.0
        rest_lnorm: 0.996
    LTpT_R11:
      class: fallback
      why: 'r: LT -0.0873 m < 0; l: LT -0.1456 m < 0'
      r:
        line: 1189
        force_N: 40.1381
        range:
        - 0.811548
        - 1.27974
        lengthrange_m:
        - 0.179792
        - 0.333909
        L0_formula_m: 0.329175
        LT_formula_m: -0.087349
        rest_length_source_m: 0.218046
        rest_lnorm_source: 0.9278
        rest_inside_lengthrange: true
      l:
        line: 1210
        force_N: 40.1918
        range:
        - 0.819301
        - 1.2074
        lengthrange_m:
        - 0.179792
        - 0.333909
        L0_formula_m: 0.397107
        LT_formula_m: -0.145559
        rest_length_source_m: 0.218047
        rest_lnorm_source: 0.9156
        rest_inside_lengthrange: true
      ours:
        F0_N: 40.16495
        L0_m: 0.27192
        LT_m: 0.0
        rest_lnorm: 0.9217
    LTpT_R12:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1190
        force_N: 35.665
        range:
        - 0.148745
        - 1.63708
        lengthrange_m:
        - 0.132699
        - 0.286358
        L0_formula_m: 0.103242
        LT_formula_m: 0.117342
        rest_length_source_m: 0.170753
        rest_lnorm_source: 0.5173
        rest_inside_lengthrange: true
      l:
        line: 1211
        force_N: 40.3562
        range:
        - 0.105236
        - 1.58845
        lengthrange_m:
        - 0.132696
        - 0.286359
        L0_formula_m: 0.103601
        LT_formula_m: 0.121793
        rest_length_source_m: 0.170752
        rest_lnorm_source: 0.4726
        rest_inside_lengthrange: true
      ours:
        F0_N: 38.0106
        L0_m: 0.1188756
        LT_m: 0.1374342
        rest_lnorm: 0.4949
    LTpL_L5:
      class: fallback
      why: 'r: LT -0.1342 m < 0; l: LT -0.0374 m < 0'
      r:
        line: 1212
        force_N: 56.8564
        range:
        - 0.913591
        - 1.26861
        lengthrange_m:
        - 0.0214967
        - 0.0820109
        L0_formula_m: 0.170453
        LT_formula_m: -0.134228
        rest_length_source_m: 0.037093
        rest_lnorm_source: 1.0051
        rest_inside_lengthrange: true
      l:
        line: 1217
        force_N: 57.4581
        range:
        - 0.818343
        - 1.6593
        lengthrange_m:
        - 0.0214951
        - 0.08201
        L0_formula_m: 0.07196
        LT_formula_m: -0.037393
        rest_length_source_m: 0.037093
        rest_lnorm_source: 1.0351
        rest_inside_lengthrange: true
      ours:
        F0_N: 57.15725
        L0_m: 0.0417959
        LT_m: 0.0
        rest_lnorm: 1.0201
    LTpL_L4:
      class: fallback
      why: 'r: LT -0.3121 m < 0; l: LT -0.1940 m < 0'
      r:
        line: 1213
        force_N: 51.32
        range:
        - 0.851992
        - 1.07379
        lengthrange_m:
        - 0.0349479
        - 0.125287
        L0_formula_m: 0.407303
        LT_formula_m: -0.312071
        rest_length_source_m: 0.103908
        rest_lnorm_source: 1.0213
        rest_inside_lengthrange: true
      l:
        line: 1218
        force_N: 50.5147
        range:
        - 0.817849
        - 1.14052
        lengthrange_m:
        - 0.0349547
        - 0.125294
        L0_formula_m: 0.279973
        LT_formula_m: -0.194021
        rest_length_source_m: 0.103909
        rest_lnorm_source: 1.0641
        rest_inside_lengthrange: true
      ours:
        F0_N: 50.91735
        L0_m: 0.1145418
        LT_m: 0.0
        rest_lnorm: 1.0427
    LTpL_L3:
      class: fallback
      why: 'r: LT -0.0518 m < 0; l: LT -0.0572 m < 0'
      r:
        line: 1214
        force_N: 45.454
        range:
        - 0.614467
        - 1.30984
        lengthrange_m:
        - 0.0522792
        - 0.170053
        L0_formula_m: 0.169368
        LT_formula_m: -0.051792
        rest_length_source_m: 0.125784
        rest_lnorm_source: 1.0485
        rest_inside_lengthrange: true
      l:
        line: 1219
        force_N: 46.6326
        range:
        - 0.591242
        - 1.22713
        lengthrange_m:
        - 0.052283
        - 0.170062
        L0_formula_m: 0.18522
        LT_formula_m: -0.057227
        rest_length_source_m: 0.125784
        rest_lnorm_source: 0.9881
        rest_inside_lengthrange: true
      ours:
        F0_N: 46.0433
        L0_m: 0.1419855
        LT_m: 0.0
        rest_lnorm: 1.0183
    LTpL_L2:
      class: fallback
      why: 'r: LT -0.0907 m < 0; l: LT -0.0773 m < 0'
      r:
        line: 1215
        force_N: 42.4693
        range:
        - 0.574632
        - 1.10743
        lengthrange_m:
        - 0.063885
        - 0.207223
        L0_formula_m: 0.269029
        LT_formula_m: -0.090708
        rest_length_source_m: 0.153708
        rest_lnorm_source: 0.9085
        rest_inside_lengthrange: true
      l:
        line: 1220
        force_N: 42.1939
        range:
        - 0.570017
        - 1.14887
        lengthrange_m:
        - 0.063878
        - 0.207235
        L0_formula_m: 0.247657
        LT_formula_m: -0.077291
        rest_length_source_m: 0.153708
        rest_lnorm_source: 0.9327
        rest_inside_lengthrange: true
      ours:
        F0_N: 42.3316
        L0_m: 0.1919089
        LT_m: 0.0
        rest_lnorm: 0.9206
    LTpL_L1:
      class: fallback
      why: 'r: LT -0.0327 m < 0; l: LT -0.0272 m < 0'
      r:
        line: 1216
        force_N: 36.4777
        range:
        - 0.546243
        - 1.21168
        lengthrange_m:
        - 0.0921926
        - 0.244303
        L0_formula_m: 0.228587
        LT_formula_m: -0.032672
        rest_length_source_m: 0.179323
        rest_lnorm_source: 0.9274
        rest_inside_lengthrange: true
      l:
        line: 1221
        force_N: 36.2224
        range:
        - 0.551316
        - 1.25352
        lengthrange_m:
        - 0.0921917
        - 0.244313
        L0_formula_m: 0.216634
        LT_formula_m: -0.027242
        rest_length_source_m: 0.179326
        rest_lnorm_source: 0.9535
        rest_inside_lengthrange: true
      ours:
        F0_N: 36.35005
        L0_m: 0.2191662
        LT_m: 0.0
        rest_lnorm: 0.9405
    MF_m1s:
      class: fallback
      why: 'r: resting length 0.0388 m outside lengthrange [0.0436995, 0.0882266]; l: LT -0.0518 m < 0,
        resting length 0.0388 m outside lengthrange [0.0436974, 0.0882251]'
      r:
        line: 1258
        force_N: 19.2232
        range:
        - 0.737702
        - 1.57373
        lengthrange_m:
        - 0.0436995
        - 0.0882266
        L0_formula_m: 0.05326
        LT_formula_m: 0.004409
        rest_length_source_m: 0.038799
        rest_lnorm_source: 0.6457
        rest_inside_lengthrange: false
      l:
        line: 1283
        force_N: 19.0756
        range:
        - 0.76924
        - 1.12791
        lengthrange_m:
        - 0.0436974
        - 0.0882251
        L0_formula_m: 0.124147
        LT_formula_m: -0.051801
        rest_length_source_m: 0.038796
        rest_lnorm_source: 0.7298
        rest_inside_lengthrange: false
      ours:
        F0_N: 19.1494
        L0_m: 0.0445948
        LT_m: 0.0
        rest_lnorm: 1.0
    MF_m1t.1:
      class: fallback
      why: 'r: LT -0.0113 m < 0, resting length 0.0620 m outside lengthrange [0.0643808, 0.125243]; l:
        resting length 0.0620 m outside lengthrange [0.0643794, 0.125242]'
      r:
        line: 1259
        force_N: 20.5758
        range:
        - 0.77826
        - 1.40443
        lengthrange_m:
        - 0.0643808
        - 0.125243
        L0_formula_m: 0.097198
        LT_formula_m: -0.011264
        rest_length_source_m: 0.061998
        rest_lnorm_source: 0.7537
        rest_inside_lengthrange: false
      l:
        line: 1284
        force_N: 20.5876
        range:
        - 0.758422
        - 1.57285
        lengthrange_m:
        - 0.0643794
        - 0.125242
        L0_formula_m: 0.07473
        LT_formula_m: 0.007702
        rest_length_source_m: 0.061996
        rest_lnorm_source: 0.7265
        rest_inside_lengthrange: false
      ours:
        F0_N: 20.5817
        L0_m: 0.0712614
        LT_m: 0.0
        rest_lnorm: 1.0
    MF_m1t.2:
      class: fallback
      why: 'r: LT -0.1595 m < 0, resting length 0.0756 m outside lengthrange [0.0766338, 0.183037]; l:
        LT -0.0783 m < 0, resting length 0.0756 m outside lengthrange [0.0766338, 0.183037]'
      r:
        line: 1260
        force_N: 17.2983
        range:
        - 0.852359
        - 1.23647
        lengthrange_m:
        - 0.0766338
        - 0.183037
        L0_formula_m: 0.277012
        LT_formula_m: -0.15948
        rest_length_source_m: 0.075582
        rest_lnorm_source: 0.8486
        rest_inside_lengthrange: false
      l:
        line: 1285
        force_N: 17.4105
        range:
        - 0.787627
        - 1.32864
        lengthrange_m:
        - 0.0766338
        - 0.183037
        L0_formula_m: 0.196674
        LT_formula_m: -0.078272
        rest_length_source_m: 0.075582
        rest_lnorm_source: 0.7823
        rest_inside_lengthrange: false
      ours:
        F0_N: 17.3544
        L0_m: 0.0868762
        LT_m: 0.0
        rest_lnorm: 1.0
    MF_m1t.3:
      class: fallback
      why: 'r: LT -0.1322 m < 0; l: LT -0.3781 m < 0'
      r:
        line: 1261
        force_N: 29.1992
        range:
        - 0.717308
        - 1.29386
        lengthrange_m:
        - 0.0595619
        - 0.213699
        L0_formula_m: 0.267343
        LT_formula_m: -0.132205
        rest_length_source_m: 0.132396
        rest_lnorm_source: 0.9897
        rest_inside_lengthrange: true
      l:
        line: 1286
        force_N: 28.4453
        range:
        - 0.793131
        - 1.07252
        lengthrange_m:
        - 0.0595466
        - 0.213709
        L0_formula_m: 0.551784
        LT_formula_m: -0.37809
        rest_length_source_m: 0.132396
        rest_lnorm_source: 0.9252
        rest_inside_lengthrange: true
      ours:
        F0_N: 28.82225
        L0_m: 0.1589424
        LT_m: 0.0
        rest_lnorm: 0.9575
    MF_m2s:
      class: fallback
      why: 'r: LT -0.0021 m < 0; l: LT -0.0015 m < 0'
      r:
        line: 1262
        force_N: 18.8683
        range:
        - 0.798899
        - 1.50432
        lengthrange_m:
        - 0.0422876
        - 0.0815015
        L0_formula_m: 0.055589
        LT_formula_m: -0.002123
        rest_length_source_m: 0.044178
        rest_lnorm_source: 0.8329
        rest_inside_lengthrange: true
      l:
        line: 1287
        force_N: 18.8709
        range:
        - 0.885418
        - 1.67819
        lengthrange_m:
        - 0.0422871
        - 0.0815009
        L0_formula_m: 0.049464
        LT_formula_m: -0.001509
        rest_length_source_m: 0.044177
        rest_lnorm_source: 0.9236
        rest_inside_lengthrange: true
      ours:
        F0_N: 18.8696
        L0_m: 0.0578171
        LT_m: 0.0
        rest_lnorm: 0.8783
    MF_m2t.1:
      class: fallback
      why: 'r: LT -1.7570 m < 0; l: LT -0.0802 m < 0'
      r:
        line: 1263
        force_N: 18.4379
        range:
        - 0.976215
        - 1.02644
        lengthrange_m:
        - 0.0469215
        - 0.139729
        L0_formula_m: 1.847835
        LT_formula_m: -1.756962
        rest_length_source_m: 0.052725
        rest_lnorm_source: 0.9794
        rest_inside_lengthrange: true
      l:
        line: 1288
        force_N: 18.8482
        range:
        - 0.829963
        - 1.43599
        lengthrange_m:
        - 0.0469176
        - 0.139732
        L0_formula_m: 0.153152
        LT_formula_m: -0.080193
        rest_length_source_m: 0.052726
        rest_lnorm_source: 0.8679
        rest_inside_lengthrange: true
      ours:
        F0_N: 18.64305
        L0_m: 0.0656157
        LT_m: 0.0
        rest_lnorm: 0.9236
    MF_m2t.2:
      class: fallback
      why: 'r: LT -0.0905 m < 0; l: LT -0.1141 m < 0'
      r:
        line: 1264
        force_N: 48.1255
        range:
        - 0.785707
        - 1.55253
        lengthrange_m:
        - 0.04298
        - 0.173224
        L0_formula_m: 0.169849
        LT_formula_m: -0.090471
        rest_length_source_m: 0.114891
        rest_lnorm_source: 1.2091
        rest_inside_lengthrange: true
      l:
        line: 1289
        force_N: 48.246
        range:
        - 0.758344
        - 1.38739
        lengthrange_m:
        - 0.042969
        - 0.173236
        L0_formula_m: 0.207087
        LT_formula_m: -0.114074
        rest_length_source_m: 0.114891
        rest_lnorm_source: 1.1057
        rest_inside_lengthrange: true
      ours:
        F0_N: 48.18575
        L0_m: 0.1141026
        LT_m: 0.0
        rest_lnorm: 1.1574
    MF_m2t.3:
      class: fallback
      why: 'r: LT -0.1699 m < 0; l: LT -0.0868 m < 0'
      r:
        line: 1265
        force_N: 47.9922
        range:
        - 0.731759
        - 1.12388
        lengthrange_m:
        - 0.0554552
        - 0.176219
        L0_formula_m: 0.307976
        LT_formula_m: -0.169909
        rest_length_source_m: 0.12721
        rest_lnorm_source: 0.9647
        rest_inside_lengthrange: true
      l:
        line: 1290
        force_N: 48.4229
        range:
        - 0.837177
        - 1.54527
        lengthrange_m:
        - 0.0558172
        - 0.176465
        L0_formula_m: 0.170384
        LT_formula_m: -0.086824
        rest_length_source_m: 0.126894
        rest_lnorm_source: 1.2543
        rest_inside_lengthrange: true
      ours:
        F0_N: 48.20755
        L0_m: 0.1316176
        LT_m: 0.0
        rest_lnorm: 1.1095
    MF_m3s:
      class: fallback
      why: 'r: LT -0.0276 m < 0; l: LT -0.0598 m < 0'
      r:
        line: 1266
        force_N: 26.5912
        range:
        - 0.688431
        - 1.54259
        lengthrange_m:
        - 0.0303327
        - 0.102168
        L0_formula_m: 0.084101
        LT_formula_m: -0.027565
        rest_length_source_m: 0.032293
        rest_lnorm_source: 0.7117
        rest_inside_lengthrange: true
      l:
        line: 1291
        force_N: 26.3035
        range:
        - 0.762266
        - 1.3719
        lengthrange_m:
        - 0.0302117
        - 0.102183
        L0_formula_m: 0.118057
        LT_formula_m: -0.059779
        rest_length_source_m: 0.03254
        rest_lnorm_source: 0.782
        rest_inside_lengthrange: true
      ours:
        F0_N: 26.44735
        L0_m: 0.0498879
        LT_m: 0.0
        rest_lnorm: 0.7469
    MF_m3t.1:
      class: fallback
      why: 'r: LT -0.3510 m < 0; l: LT -0.1017 m < 0'
      r:
        line: 1267
        force_N: 26.1118
        range:
        - 0.846955
        - 1.00361
        lengthrange_m:
        - 0.0876118
        - 0.168732
        L0_formula_m: 0.517827
        LT_formula_m: -0.350964
        rest_length_source_m: 0.144591
        rest_lnorm_source: 0.957
        rest_inside_lengthrange: true
      l:
        line: 1292
        force_N: 26.1353
        range:
        - 0.919958
        - 1.31079
        lengthrange_m:
        - 0.088171
        - 0.16882
        L0_formula_m: 0.206352
        LT_formula_m: -0.101664
        rest_length_source_m: 0.144463
        rest_lnorm_source: 1.1928
        rest_inside_lengthrange: true
      ours:
        F0_N: 26.12355
        L0_m: 0.1545497
        LT_m: 0.0
        rest_lnorm: 1.0749
    MF_m3t.2:
      class: fallback
      why: 'r: LT -0.4439 m < 0'
      r:
        line: 1268
        force_N: 25.2485
        range:
        - 0.904836
        - 1.05071
        lengthrange_m:
        - 0.0661125
        - 0.14834
        L0_formula_m: 0.563689
        LT_formula_m: -0.443933
        rest_length_source_m: 0.124868
        rest_lnorm_source: 1.0091
        rest_inside_lengthrange: true
      l:
        line: 1293
        force_N: 27.1617
        range:
        - 0.69285
        - 1.73248
        lengthrange_m:
        - 0.0661069
        - 0.148347
        L0_formula_m: 0.079105
        LT_formula_m: 0.011299
        rest_length_source_m: 0.124867
        rest_lnorm_source: 1.4357
        rest_inside_lengthrange: true
      ours:
        F0_N: 26.2051
        L0_m: 0.1174164
        LT_m: 0.0
        rest_lnorm: 1.2224
    MF_m3t.3:
      class: fallback
      why: 'r: LT -0.8163 m < 0; l: LT -0.0297 m < 0'
      r:
        line: 1269
        force_N: 25.3773
        range:
        - 0.939258
        - 1.02678
        lengthrange_m:
        - 0.0661125
        - 0.14834
        L0_formula_m: 0.939507
        LT_formula_m: -0.816327
        rest_length_source_m: 0.124868
        rest_lnorm_source: 1.0018
        rest_inside_lengthrange: true
      l:
        line: 1294
        force_N: 25.609
        range:
        - 0.753929
        - 1.40105
        lengthrange_m:
        - 0.0661069
        - 0.148347
        L0_formula_m: 0.127086
        LT_formula_m: -0.029707
        rest_length_source_m: 0.124867
        rest_lnorm_source: 1.2163
        rest_inside_lengthrange: true
      ours:
        F0_N: 25.49315
        L0_m: 0.1294138
        LT_m: 0.0
        rest_lnorm: 1.109
    MF_m4s:
      class: fallback
      why: 'r: LT -1.0136 m < 0; l: LT -0.0654 m < 0'
      r:
        line: 1270
        force_N: 25.2149
        range:
        - 0.955011
        - 1.006
        lengthrange_m:
        - 0.0372014
        - 0.0933067
        L0_formula_m: 1.100341
        LT_formula_m: -1.013637
        rest_length_source_m: 0.041876
        rest_lnorm_source: 0.9593
        rest_inside_lengthrange: true
      l:
        line: 1295
        force_N: 25.8584
        range:
        - 0.856098
        - 1.32056
        lengthrange_m:
        - 0.0375139
        - 0.0933657
        L0_formula_m: 0.120251
        LT_formula_m: -0.065432
        rest_length_source_m: 0.041739
        rest_lnorm_source: 0.8912
        rest_inside_lengthrange: true
      ours:
        F0_N: 25.53665
        L0_m: 0.0519363
        LT_m: 0.0
        rest_lnorm: 0.9252
    MF_m4t.1:
      class: fallback
      why: 'r: LT -0.0598 m < 0; l: LT -0.3225 m < 0'
      r:
        line: 1271
        force_N: 23.2997
        range:
        - 0.946779
        - 1.46373
        lengthrange_m:
        - 0.0494169
        - 0.109044
        L0_formula_m: 0.115344
        LT_formula_m: -0.059788
        rest_length_source_m: 0.055251
        rest_lnorm_source: 0.9974
        rest_inside_lengthrange: true
      l:
        line: 1296
        force_N: 22.5267
        range:
        - 0.924204
        - 1.07335
        lengthrange_m:
        - 0.0489537
        - 0.108897
        L0_formula_m: 0.40191
        LT_formula_m: -0.322493
        rest_length_source_m: 0.0554
        rest_lnorm_source: 0.9402
        rest_inside_lengthrange: true
      ours:
        F0_N: 22.9132
        L0_m: 0.0656395
        LT_m: 0.0
        rest_lnorm: 0.9688
    MF_m4t.2:
      class: fallback
      why: 'r: LT -0.0555 m < 0; l: LT -1.6310 m < 0'
      r:
        line: 1272
        force_N: 23.4914
        range:
        - 0.971033
        - 1.42252
        lengthrange_m:
        - 0.0703966
        - 0.128943
        L0_formula_m: 0.129675
        LT_formula_m: -0.055522
        rest_length_source_m: 0.125181
        rest_lnorm_source: 1.3935
        rest_inside_lengthrange: true
      l:
        line: 1297
        force_N: 22.6363
        range:
        - 0.973591
        - 1.0071
        lengthrange_m:
        - 0.0703918
        - 0.128949
        L0_formula_m: 1.747507
        LT_formula_m: -1.630965
        rest_length_source_m: 0.125181
        rest_lnorm_source: 1.0049
        rest_inside_lengthrange: true
      ours:
        F0_N: 23.06385
        L0_m: 0.1199826
        LT_m: 0.0
        rest_lnorm: 1.1992
    MF_m4t.3:
      class: fallback
      why: 'l: LT -0.0033 m < 0'
      r:
        line: 1273
        force_N: 24.0943
        range:
        - 0.714842
        - 1.79938
        lengthrange_m:
        - 0.0848742
        - 0.150553
        L0_formula_m: 0.060559
        LT_formula_m: 0.041584
        rest_length_source_m: 0.138692
        rest_lnorm_source: 1.6035
        rest_inside_lengthrange: true
      l:
        line: 1298
        force_N: 23.5128
        range:
        - 0.902947
        - 1.57568
        lengthrange_m:
        - 0.084869
        - 0.150554
        L0_formula_m: 0.097639
        LT_formula_m: -0.003294
        rest_length_source_m: 0.138692
        rest_lnorm_source: 1.4542
        rest_inside_lengthrange: true
      ours:
        F0_N: 23.80355
        L0_m: 0.1042714
        LT_m: 0.0
        rest_lnorm: 1.5289
    MF_m5s:
      class: fallback
      why: 'r: LT -0.3312 m < 0; l: LT -0.0388 m < 0'
      r:
        line: 1274
        force_N: 11.1762
        range:
        - 0.936675
        - 1.05202
        lengthrange_m:
        - 0.0125925
        - 0.0549297
        L0_formula_m: 0.367048
        LT_formula_m: -0.331213
        rest_length_source_m: 0.019547
        rest_lnorm_source: 0.9556
        rest_inside_lengthrange: true
      l:
        line: 1299
        force_N: 12.2075
        range:
        - 0.891937
        - 1.62632
        lengthrange_m:
        - 0.0125952
        - 0.0549305
        L0_formula_m: 0.057647
        LT_formula_m: -0.038823
        rest_length_source_m: 0.019548
        rest_lnorm_source: 1.0125
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.69185
        L0_m: 0.0228319
        LT_m: 0.0
        rest_lnorm: 0.9841
    MF_m5t.1:
      class: source
      why: both sides physical (LT >= 0, resting length inside lengthrange) and agreeing within x1.25
      r:
        line: 1275
        force_N: 11.5269
        range:
        - 0.76847
        - 1.53972
        lengthrange_m:
        - 0.0827399
        - 0.125701
        L0_formula_m: 0.055703
        LT_formula_m: 0.039934
        rest_length_source_m: 0.090634
        rest_lnorm_source: 0.9102
        rest_inside_lengthrange: true
      l:
        line: 1300
        force_N: 11.5289
        range:
        - 0.706581
        - 1.61954
        lengthrange_m:
        - 0.0827436
        - 0.125703
        L0_formula_m: 0.047055
        LT_formula_m: 0.049495
        rest_length_source_m: 0.090633
        rest_lnorm_source: 0.8742
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.5279
        L0_m: 0.0590565
        LT_m: 0.051396
        rest_lnorm: 0.8937
    MF_m5t.2:
      class: fallback
      why: 'r: LT -0.0414 m < 0'
      r:
        line: 1276
        force_N: 10.9307
        range:
        - 0.926575
        - 1.35993
        lengthrange_m:
        - 0.0561292
        - 0.101751
        L0_formula_m: 0.105276
        LT_formula_m: -0.041417
        rest_length_source_m: 0.067018
        rest_lnorm_source: 1.03
        rest_inside_lengthrange: true
      l:
        line: 1301
        force_N: 11.3269
        range:
        - 0.809042
        - 1.4756
        lengthrange_m:
        - 0.0609959
        - 0.105349
        L0_formula_m: 0.06654
        LT_formula_m: 0.007162
        rest_length_source_m: 0.066997
        rest_lnorm_source: 0.8992
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.1288
        L0_m: 0.0798452
        LT_m: 0.0
        rest_lnorm: 0.9646
    MF_m5t.3:
      class: fallback
      why: 'r: LT -0.0009 m < 0; l: LT -0.7176 m < 0'
      r:
        line: 1277
        force_N: 12.5785
        range:
        - 0.895612
        - 1.67615
        lengthrange_m:
        - 0.043602
        - 0.0823499
        L0_formula_m: 0.049643
        LT_formula_m: -0.000858
        rest_length_source_m: 0.047025
        rest_lnorm_source: 0.9646
        rest_inside_lengthrange: true
      l:
        line: 1302
        force_N: 11.3739
        range:
        - 0.97622
        - 1.0408
        lengthrange_m:
        - 0.0405796
        - 0.0907356
        L0_formula_m: 0.776649
        LT_formula_m: -0.717601
        rest_length_source_m: 0.046939
        rest_lnorm_source: 0.9844
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.9762
        L0_m: 0.0554157
        LT_m: 0.0
        rest_lnorm: 0.9745
    MF_m1.laminar:
      class: fallback
      why: 'r: LT -0.0447 m < 0, resting length 0.0268 m outside lengthrange [0.027783, 0.0581624]; l:
        LT -0.0041 m < 0, resting length 0.0268 m outside lengthrange [0.027783, 0.0581624]'
      r:
        line: 1278
        force_N: 9.15012
        range:
        - 0.780447
        - 1.10765
        lengthrange_m:
        - 0.027783
        - 0.0581624
        L0_formula_m: 0.092846
        LT_formula_m: -0.044678
        rest_length_source_m: 0.026752
        rest_lnorm_source: 0.7693
        rest_inside_lengthrange: false
      l:
        line: 1303
        force_N: 9.24702
        range:
        - 0.732637
        - 1.43104
        lengthrange_m:
        - 0.027783
        - 0.0581624
        L0_formula_m: 0.043498
        LT_formula_m: -0.004086
        rest_length_source_m: 0.026752
        rest_lnorm_source: 0.7089
        rest_inside_lengthrange: false
      ours:
        F0_N: 9.19857
        L0_m: 0.0307499
        LT_m: 0.0
        rest_lnorm: 1.0
    MF_m2.laminar:
      class: fallback
      why: 'r: LT -0.0042 m < 0, resting length 0.0229 m outside lengthrange [0.023229, 0.0508347]; l:
        resting length 0.0229 m outside lengthrange [0.023229, 0.0508347]'
      r:
        line: 1279
        force_N: 10.7147
        range:
        - 0.694505
        - 1.39345
        lengthrange_m:
        - 0.023229
        - 0.0508347
        L0_formula_m: 0.039496
        LT_formula_m: -0.004201
        rest_length_source_m: 0.022872
        rest_lnorm_source: 0.6855
        rest_inside_lengthrange: false
      l:
        line: 1304
        force_N: 10.7238
        range:
        - 0.673489
        - 1.59407
        lengthrange_m:
        - 0.023229
        - 0.0508347
        L0_formula_m: 0.029987
        LT_formula_m: 0.003033
        rest_length_source_m: 0.022872
        rest_lnorm_source: 0.6616
        rest_inside_lengthrange: false
      ours:
        F0_N: 10.71925
        L0_m: 0.0262895
        LT_m: 0.0
        rest_lnorm: 1.0
    MF_m3.laminar:
      class: fallback
      why: 'r: LT -0.0024 m < 0; l: LT -0.0006 m < 0'
      r:
        line: 1280
        force_N: 11.1801
        range:
        - 0.715733
        - 1.38852
        lengthrange_m:
        - 0.0233145
        - 0.0475018
        L0_formula_m: 0.035951
        LT_formula_m: -0.002417
        rest_length_source_m: 0.024654
        rest_lnorm_source: 0.753
        rest_inside_lengthrange: true
      l:
        line: 1305
        force_N: 11.2397
        range:
        - 0.689678
        - 1.38758
        lengthrange_m:
        - 0.0233145
        - 0.0475018
        L0_formula_m: 0.034657
        LT_formula_m: -0.000588
        rest_length_source_m: 0.024654
        rest_lnorm_source: 0.7283
        rest_inside_lengthrange: true
      ours:
        F0_N: 11.2099
        L0_m: 0.0382604
        LT_m: 0.0
        rest_lnorm: 0.7407
    MF_m4.laminar:
      class: fallback
      why: 'r: LT -0.3274 m < 0; l: LT -0.0634 m < 0'
      r:
        line: 1281
        force_N: 7.9503
        range:
        - 0.898838
        - 1.0533
        lengthrange_m:
        - 0.0179245
        - 0.0772614
        L0_formula_m: 0.384152
        LT_formula_m: -0.327366
        rest_length_source_m: 0.025137
        rest_lnorm_source: 0.9176
        rest_inside_lengthrange: true
      l:
        line: 1306
        force_N: 8.16546
        range:
        - 0.805485
        - 1.39311
        lengthrange_m:
        - 0.0179245
        - 0.0772614
        L0_formula_m: 0.100977
        LT_formula_m: -0.063411
        rest_length_source_m: 0.025137
        rest_lnorm_source: 0.8769
        rest_inside_lengthrange: true
      ours:
        F0_N: 8.05788
        L0_m: 0.0322017
        LT_m: 0.0
        rest_lnorm: 0.8973
    MF_m5.laminar:
      class: fallback
      why: 'r: LT -0.0203 m < 0, resting length 0.0744 m outside lengthrange [0.0246611, 0.0628798]; l:
        LT -0.1051 m < 0, resting length 0.0744 m outside lengthrange [0.0246755, 0.0628863]'
      r:
        line: 1282
        force_N: 17.9982
        range:
        - 0.85228
        - 1.57668
        lengthrange_m:
        - 0.0246611
        - 0.0628798
        L0_formula_m: 0.052759
        LT_formula_m: -0.020304
        rest_length_source_m: 0.074424
        rest_lnorm_source: 1.7955
        rest_inside_lengthrange: false
      l:
        line: 1307
        force_N: 17.4374
        range:
        - 0.912318
        - 1.18098
        lengthrange_m:
        - 0.0246755
        - 0.0628863
        L0_formula_m: 0.142226
        LT_formula_m: -0.10508
        rest_length_source_m: 0.074424
        rest_lnorm_source: 1.2621
        rest_inside_lengthrange: false
      ours:
        F0_N: 17.7178
        L0_m: 0.0855447
        LT_m: 0.0
        rest_lnorm: 1.0
symmetry:
  method: each right site p_R and its left partner p_L (same index in the tendon) are replaced by m =
    (p_R + M p_L)/2 and M m, M = diag(1, -1, 1); F0, L0, LT are pair means (see parameters.rule)
  source_sign_errors:
  - muscle: LTpT_T12_l
    site: LTpT_T12_l_LTpT_t12_R-P1
    line: 148
    partner_site: LTpT_T12_r_LTpT_t12_R-P1
    partner_line: 136
    y_m: -0.032103
    partner_y_m: -0.032103
    mirror_distance_m: 0.064207
  - muscle: LTpT_T12_l
    site: LTpT_T12_l_LTpT_t12_R-P2
    line: 278
    partner_site: LTpT_T12_r_LTpT_t12_R-P2
    partner_line: 263
    y_m: -0.029011
    partner_y_m: -0.029011
    mirror_distance_m: 0.058023
  - muscle: LTpT_T12_l
    site: LTpT_T12_l_LTpT_t12_R-P3
    line: 337
    partner_site: LTpT_T12_r_LTpT_t12_R-P3
    partner_line: 324
    y_m: -0.027468
    partner_y_m: -0.027468
    mirror_distance_m: 0.054936
  - muscle: LTpT_T12_l
    site: LTpT_T12_l_LTpT_t12_R-P2_0
    line: 423
    partner_site: LTpT_T12_r_LTpT_t12_R-P2_0
    partner_line: 405
    y_m: -0.025924
    partner_y_m: -0.025924
    mirror_distance_m: 0.051849
  - muscle: LTpT_T12_l
    site: LTpT_T12_l_LTpT_t12_R-P2_1
    line: 634
    partner_site: LTpT_T12_r_LTpT_t12_R-P2_1
    partner_line: 588
    y_m: -0.020896
    partner_y_m: -0.020896
    mirror_distance_m: 0.041793
  source_sign_error_rule: a left site whose unmirrored position is closer to its right partner than its
    mirror image and lies more than 1 mm off the mid-plane (the source did not negate z) is replaced by
    the mirrored right site
  worst_point_asymmetry_m: 0.0014654
  worst_point_asymmetry_pair: MF_m2t.3
  per_pair_max_point_asymmetry_m:
    IL_L1: 3.0e-07
    IL_L2: 3.0e-07
    IL_L3: 3.0e-07
    IL_L4: 4.0e-07
    IL_R5: 3.2e-06
    IL_R6: 5.8e-06
    IL_R7: 4.5e-06
    IL_R8: 4.2e-06
    IL_R9: 4.8e-06
    IL_R10: 4.8e-06
    IL_R11: 5.2e-06
    IL_R12: 5.3e-06
    LTpT_T1: 2.0e-07
    LTpT_T2: 2.0e-07
    LTpT_T3: 3.0e-07
    LTpT_T4: 3.0e-07
    LTpT_T5: 3.0e-07
    LTpT_T6: 5.6e-06
    LTpT_T7: 3.9e-06
    LTpT_T8: 4.9e-06
    LTpT_T9: 3.0e-07
    LTpT_T10: 3.0e-07
    LTpT_T11: 5.5e-06
    LTpT_T12: 0.0
    LTpT_R4: 5.5e-06
    LTpT_R5: 5.1e-06
    LTpT_R6: 5.2e-06
    LTpT_R7: 5.7e-06
    LTpT_R8: 4.2e-06
    LTpT_R9: 2.2e-06
    LTpT_R10: 4.3e-06
    LTpT_R11: 5.9e-06
    LTpT_R12: 5.6e-06
    LTpL_L5: 4.1e-06
    LTpL_L4: 1.5e-06
    LTpL_L3: 3.0e-07
    LTpL_L2: 5.8e-06
    LTpL_L1: 5.8e-06
    MF_m1s: 4.8e-06
    MF_m1t.1: 5.0e-06
    MF_m1t.2: 3.0e-07
    MF_m1t.3: 2.0e-07
    MF_m2s: 2.3e-06
    MF_m2t.1: 5.6e-06
    MF_m2t.2: 1.3e-06
    MF_m2t.3: 0.0014654
    MF_m3s: 0.0006173
    MF_m3t.1: 0.0014346
    MF_m3t.2: 4.1e-06
    MF_m3t.3: 4.1e-06
    MF_m4s: 0.0004798
    MF_m4t.1: 0.0007356
    MF_m4t.2: 3.8e-06
    MF_m4t.3: 1.4e-06
    MF_m5s: 4.5e-06
    MF_m5t.1: 5.0e-06
    MF_m5t.2: 0.0001825
    MF_m5t.3: 0.0005166
    MF_m1.laminar: 2.0e-07
    MF_m2.laminar: 3.0e-07
    MF_m3.laminar: 3.0e-07
    MF_m4.laminar: 3.0e-07
    MF_m5.laminar: 4.0e-07
  worst_force_asymmetry_relative: 0.373191
  worst_force_asymmetry_pair: LTpT_T1
rest_state:
  pose: default pose (t = 0), activation 0, velocity 0, rigid tendon (spine_model.laws.muscle)
  passive_curve: spine_model.laws.muscle FIBRE_FORCE_LENGTH_CURVE (zero at and below the optimal fibre
    length)
summary:
  n_muscles: 126
  n_included: 126
  groups:
    iliocostalis:
      prefixes:
      - IL
      n_muscles: 24
      n_included: 24
      n_excluded: 0
      F_max_total_included_N: 1176.3046
      F_max_total_source_N: 1176.3046
      n_parameters_source: 6
      n_parameters_fallback: 18
    longissimus:
      prefixes:
      - LTpL
      - LTpT
      n_muscles: 52
      n_included: 52
      n_excluded: 0
      F_max_total_included_N: 1557.36761
      F_max_total_source_N: 1557.36761
      n_parameters_source: 10
      n_parameters_fallback: 42
    multifidus:
      prefixes:
      - MF
      n_muscles: 50
      n_included: 50
      n_excluded: 0
      F_max_total_included_N: 1045.2565
      F_max_total_source_N: 1045.2565
      n_parameters_source: 2
      n_parameters_fallback: 48
  F_max_total_included_N: 3778.92871
  F_max_total_source_N: 3778.92871
  excluded: {}
  n_path_points: 420
  body_rule_counts:
    mjcf_body: 292
    nearest: 70
    named_level: 58
  named_level_differs_from_nearest:
    IL_R10_r[2]: T10 (nearest T11)
  normalised_fibre_length_rest_min: 0.494914
  normalised_fibre_length_rest_min_muscle: LTpT_R12_r
  normalised_fibre_length_rest_max: 1.52886
  normalised_fibre_length_rest_max_muscle: MF_m4t.3_r
  n_normalised_fibre_length_rest_outside_0.8_1.2: 12
  total_passive_force_rest_N: 47.311918
  slack_tendon_at_rest: []
  worst_left_right_point_asymmetry_m: 0.0014654
  worst_left_right_point_asymmetry_pair: MF_m2t.3
  worst_left_right_point_asymmetry_point_index: 1
  worst_left_right_force_asymmetry_relative: 0.373191
  worst_left_right_force_asymmetry_pair: LTpT_T1
  worst_left_right_L0_formula_ratio: 15.6448
  worst_left_right_L0_formula_ratio_pair: MF_m5t.3
  n_source_sign_errors_repaired: 5
caveats:
- 'Fallback parameters (most muscles) are an ASSUMPTION: with LT = 0 the fibre is the whole MTU, so a
  given MTU stretch changes the normalised fibre length less than with a tendon (flatter force-length
  relation, lower passive stiffness). The source-class pairs have tendons of 0.30-0.70 of the rest MTU
  length in the longissimus and 0.15-0.48 in the iliocostalis (lumbar part), so for long-tendon fascicles
  the fallback fibre is likely too long.'
- F0 is the converted (apparently fitted) MyoTorso force (left and right differ up to the worst_force_asymmetry
  above), not Christophy's original value (not available here).
- 'Straight segments: MyoTorso''s wrap geoms (back cylinders, chest spheres) are not modelled; at the
  default pose they change the lengths by at most 1.2 mm.'
- 'Rib attachments ride on the vertebra of the same number and via points on the nearest vertebra: the
  rib cage is rigid with its vertebrae (as thoracolumbar_bodies.csv lumps it).'
- 'LTpT_T1 / LTpT_T2 run from L1 / L2 to T1 / T2: in MyoTorso L1-torso is rigid, so their source parameters
  were fitted on (almost) no excursion; in our model they span the thoracic joints.'
- 'The rigid tendon and the curves are this model''s (spine_model.laws.muscle), not MuJoCo''s. MyoTorso''s
  active force-length curve spans l~ = lmin 0 ... lmax 2 (wider than the Millard curve, 0.44-1.81): fibres
  resting far from l~ = 1 (the normalised_fibre_length_rest extremes in the summary, e.g. LTpT_R12 at
  0.49) give much less active force here than in MyoTorso.'
