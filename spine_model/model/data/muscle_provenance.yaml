description: Muscle set of spine_model (parameters, paths at the default pose, resting state) derived
  from the 72 muscles of the OpenSim HYOID 1.2 head-neck model.
generated_by: derivation/muscles.py (deterministic; rerun reproduces the files byte for byte)
outputs:
- spine_model/model/data/muscles.csv
- spine_model/model/data/muscle_paths.csv
- spine_model/model/data/muscle_provenance.yaml
source:
  model: HYOID 1.2 (HYOID_1.2_ScaledStrenght_UpdatedInertia.osim, OpenSim 4.0 format), ForceSet
  citation: Mortensen JD, Vasavada AN, Merryweather AS (2018) The inclusion of hyoid muscles improve moment
    generating capacity and dynamic simulations in musculoskeletal models of the head and neck. PLoS ONE
    13(6):e0199912; base model Vasavada AN, Li S, Delp SL (1998) Spine 23(4):412-422
  repository: MyoHub/myoconverter, folder models/osim/Neck6D/
  commit: cadf38059367a51239e6dc28c9fbe8b8fbd5149f
  licence: MIT (model, LICENSE_model_MIT.txt, copyright 2018); myoconverter repository Apache-2.0
  files:
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/README.md
    sha1: 3cc1c5c739fd7e623c6c8a032b0d5c94faf15680
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim
    sha1: 1850e8f892aad97d2921fc5e03c59533a80311af
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/tlspine.vtp
    sha1: 897b06d1551986edbe9465f7eefb383c37ba055d
  note: tlspine.vtp is read (through derivation/geometry.py) only for the origin (T1 superior end-plate
    centre)
columns:
  muscles.csv:
    name: .osim muscle name
    group: 'anatomical ObjectGroup of the .osim ForceSet (left muscles: group of the right-side name when
      the .osim lists only that)'
    side: 'right (no suffix, OpenSim +z) / left (suffix _L); checked: left muscles lie at y > 0'
    max_isometric_force_N: .osim max_isometric_force [N]
    optimal_fibre_length_m: .osim optimal_fiber_length [m]
    tendon_slack_length_m: .osim tendon_slack_length [m]
    pennation_at_optimal_rad: .osim pennation_angle_at_optimal [rad]
    n_points: active path points at the default pose
    included: true / false (see note)
    note: exclusion reason, lumped OpenSim bodies, hyoid end, resting-state remarks
    source: .osim lines of the muscle and of its parameters and group
    function_groups: functional ObjectGroups of the .osim (flexion, extension, lat_bending, rotation_contra,
      rotation_ipsi); semicolon-separated
    mirror_of: the left/right partner
    mtu_length_rest_m: path length at the default pose [m]
    fibre_length_rest_m: fibre length with the rigid tendon, sqrt((l_MTU - l_Ts)^2 + (l_opt sin alpha_opt)^2)
      [m] (spine_model.laws.muscle.rigid_tendon_fibre_kinematics)
    normalised_fibre_length_rest: fibre_length_rest_m / optimal_fibre_length_m [-]
    pennation_rest_rad: pennation angle at rest [rad]
    passive_force_rest_N: passive MTU force at rest, activation 0, rigid tendon [N] (spine_model.laws.muscle.muscle_force)
  muscle_paths.csv:
    muscle: muscle name
    point_index: 0-based order along the path (origin first, as in the PathPointSet)
    body: spine_model body carrying the point
    x_m, y_m, z_m: global position in our frame at t = 0 (default pose) [m]; the builder's body frames
      are parallel to the global frame at the body CG (bodies.csv), so local = global - CG
    osim_body: OpenSim parent frame of the point
    osim_point_name: .osim point name (verbatim; HYOID reuses names, e.g. every hyoid muscle's points
      are digastricpost-P1/P2)
    kind: fixed (PathPoint) / conditional (ConditionalPathPoint) / moving (MovingPathPoint)
    source: .osim line of the point element
frame_and_pose: 'as derivation/geometry.py (spine_model/model/data/geometry_provenance.yaml): HYOID default
  pose, ours = (x_os, -z_os, y_os), origin at the T1 superior end-plate centre; origin in OpenSim ground
  [-0.046475, 0.3604156, 0.0] m'
body_map:
  skull:
    ours: C0
    reason: HYOID skull = our head C0
  jaw:
    ours: C0
    reason: 'jaw: 0 kg in HYOID and welded to the skull (WeldJoint jawjnt): lumped into C0'
  cerv1:
    ours: C1
    reason: HYOID cerv1 = our C1
  cerv2:
    ours: C2
    reason: HYOID cerv2 = our C2
  cerv3:
    ours: C3
    reason: HYOID cerv3 = our C3
  cerv4:
    ours: C4
    reason: HYOID cerv4 = our C4
  cerv5:
    ours: C5
    reason: HYOID cerv5 = our C5
  cerv6:
    ours: C6
    reason: HYOID cerv6 = our C6
  cerv7:
    ours: C7
    reason: HYOID cerv7 = our C7
  spine:
    ours: T1
    reason: 'HYOID spine (rigid thoracolumbar spine and rest of the body) -> T1: cervical-only model,
      points on the upper thoracic spine ride rigidly on T1 as they ride on the rigid spine body in HYOID'
  ribcage:
    ours: T1
    reason: 'ribcage: welded to spine in HYOID (WeldJoint ribcagejnt): lumped into T1 (no rib or shoulder-girdle
      motion, as in HYOID)'
  rscapula:
    ours: T1
    reason: 'rscapula: welded to spine in HYOID (WeldJoint rscapulajnt): lumped into T1 (no rib or shoulder-girdle
      motion, as in HYOID)'
  lscapula:
    ours: T1
    reason: 'lscapula: welded to spine in HYOID (WeldJoint lscapulajnt): lumped into T1 (no rib or shoulder-girdle
      motion, as in HYOID)'
  rclavicle:
    ours: T1
    reason: 'rclavicle: welded to spine in HYOID (WeldJoint rclaviclejnt): lumped into T1 (no rib or shoulder-girdle
      motion, as in HYOID)'
  lclavicle:
    ours: T1
    reason: 'lclavicle: welded to spine in HYOID (WeldJoint lclaviclejnt): lumped into T1 (no rib or shoulder-girdle
      motion, as in HYOID)'
body_map_simplification: 'our model is cervical only (C0-C7 on T1): everything below C7 (the HYOID spine
  body and the ribcage, scapulae and clavicles welded to it) is T1. In HYOID these are one rigid body
  too, so the lumping changes nothing relative to the source; it does fix the shoulder girdle to T1 (trapezius,
  levator scapulae, sternocleidomastoid, scalenes, infrahyoids and the thoracic origins of splenius, semispinalis,
  longissimus and longus colli act from T1).'
hyoid:
  fact: 'HYOID 1.2 has no hyoid body (15 bodies: spine, ribcage, scapulae, clavicles, cerv7..cerv1, skull,
    jaw). The .osim defines the hyoid end of every hyoid-group muscle (ObjectGroup hyoid, l. 8527) as
    a point fixed in a vertebra frame: cerv1 for digastric_ant, geniohyoid, mylohyoid (post, ant), stylohyoid
    (lat, med); cerv3 for digastric_post, sternohyoid, sternothyroid, omohyoid. The other end is on the
    skull (mandible points are on skull, the jaw carries no point) or on the ribcage.'
  choice: 'keep the source''s attachment: hyoid-end points stay on the vertebra the .osim puts them on
    (cerv1 -> C1, cerv3 -> C3). No point is moved and no body is added.'
  why: 'it is the .osim''s own (published, MIT) modelling of the hyoid and adds no distortion relative
    to it; excluding the hyoid muscles would remove 20 of the 72 muscles and the anterior flexors whose
    inclusion is the point of the HYOID model (paper title); attaching the hyoid points to any other body
    (e.g. the skull or the mandible) would be a new, unsourced choice. Caveat: anatomically the hyoid
    floats, so in the real neck the suprahyoid and infrahyoid muscles act in series from the skull/mandible
    to the sternum; here (as in HYOID) suprahyoids act between C0 and C1, infrahyoids between T1 and C3
    and digastric_post between C0 and C3.'
  per_muscle_hyoid_end_body:
    digastric_post: C3
    digastric_ant: C1
    Geniohyoid: C1
    Mylohyoid_Post: C1
    Mylohyoid_Ant: C1
    Stylohyoid_Lat: C1
    Stylohyoid_Med: C1
    Sterno_hyoid: C3
    SternoThyroid: C3
    Omo_hyoid: C3
    digastric_post_L: C3
    digastric_ant_L: C1
    Geniohyoid_L: C1
    Mylohyoid_Post_L: C1
    Mylohyoid_Ant_L: C1
    Stylohyoid_Lat_L: C1
    Stylohyoid_Med_L: C1
    Sterno_hyoid_L: C3
    SternoThyroid_L: C3
    Omo_hyoid_L: C3
paper_groups:
  paper: 'seed paper: ''The most essential muscle groups, such as fascicles of the erector spinae and
    multifidus, are integrated.'''
  erector_spinae:
    present: true
    osim_group: ObjectGroup erectorspinae (l. 8566)
    members:
    - iliocost_cerv_c5rib
    - longissi_cap_sklc6
    - longissi_cerv_c4thx
    remark: longissimus capitis (C6 -> skull), longissimus cervicis (thorax -> C4), iliocostalis cervicis
      (ribs -> C5), each left and right; spinalis (cervicis / capitis) is not in the .osim
  multifidus:
    present: false
    osim_group: ObjectGroup multifidus (l. 8572) exists and is EMPTY
    related_present: semispinalis capitis / cervicis (ObjectGroup semispinalis, l. 8560; transversospinalis
      like the multifidus) are present
  other_sources_checked:
    myo_sim_MyoTorso/torso: '210 muscles of Christophy 2012 (MyoBack): MF_m1..m5 multifidus, LTpT, LTpL
      (longissimus), IL (iliocostalis) attach to the sacrum, L1-L5 and the rigid thorax (torso body, T1-T12
      + ribs); none reaches C0-C7, so no cervical multifidus or erector spinae fascicle for the neck.'
    myo_sim_MyoTorso/neck_branch_MyoHead/myohead.xml: MJCF conversion of the same HYOID model (same 72
      muscles); nothing new.
    myo_sim_MyoTorso/head: simple 2-DOF head attachment, no muscles.
    kinematicPassengerModel_Christophy2012_Mortensen: 'Mortensen2014_rigidTorso.osim: the same 72 muscle
      names (rescaled model), its multifidus ObjectGroup is empty as well; the Christophy and passenger
      .osim files have no muscles.'
  decision: 'no muscle added: cervical multifidus has no source here (missing, reported).'
path_treatment:
  wrap_objects: none in the .osim (every WrapObjectSet is empty, no GeometryPath has a PathWrapSet); the
    script stops if any appear. The straight-segment polyline is therefore OpenSim's path.
  conditional_points: 'none in HYOID 1.2. Rule: kept when the coordinate default lies in the range, dropped
    otherwise (a fixed-point path cannot switch)'
  moving_points: 'none in HYOID 1.2. Rule: x/y/z functions evaluated at the default coordinates'
  dropped_conditional_points: []
  via_points: consecutive points on the same spine_model body are kept (their segment is internal to the
    body, its length constant); spine_model.laws.muscle_paths gives the point forces
symmetry:
  method: left/right pairs (name, name_L) have identical parameters and body sequences (checked); each
    right point p_R and its partner p_L are replaced by m = (p_R + M p_L)/2 and M m, M = diag(1, -1, 1),
    like the landmark symmetrisation of derivation.geometry (a sagittal load must not excite lateral motion);
    the change per point is half the raw asymmetry
  raw_asymmetry: distance |p_R - M p_L| before averaging, max over the points of each pair [m]
  per_pair_max_raw_asymmetry_m:
    digastric_post: 0.0
    digastric_ant: 0.0
    Geniohyoid: 0.0012316
    Mylohyoid_Post: 0.0
    Mylohyoid_Ant: 0.0
    Stylohyoid_Lat: 0.0011265
    Stylohyoid_Med: 0.0011269
    Sterno_hyoid: 0.0
    SternoThyroid: 0.0
    Omo_hyoid: 0.0
    stern_mast: 0.0
    cleid_mast: 0.0
    cleid_occ: 0.0
    scalenus_ant: 0.0
    scalenus_med: 0.0
    scalenus_post: 0.0
    long_cap_sklc4: 0.0
    long_col_c1thx: 0.0
    long_col_c1c5: 0.0
    long_col_c5thx: 0.0
    trap_cl: 0.0
    trap_acr: 0.0
    splen_cap_sklc6: 0.0
    splen_cap_sklthx: 0.0
    splen_cerv_c3thx: 0.0
    semi_cap_sklc5: 0.0
    semi_cap_sklthx: 0.0
    semi_cerv_c3thx: 0.0
    levator_scap: 0.0
    longissi_cap_sklc6: 0.0
    longissi_cerv_c4thx: 0.0
    iliocost_cerv_c5rib: 0.0
    rectcap_post_maj: 0.0
    rectcap_post_min: 0.0
    obl_cap_sup: 0.0
    obl_cap_inf: 0.0
rest_state:
  pose: default pose (t = 0), activation 0, velocity 0, rigid tendon (spine_model.laws.muscle; the .osim
    itself uses compliant tendons, ignore_tendon_compliance false, so OpenSim's equilibrium fibre at rest
    is shorter by the tendon stretch under the resting force, zero where that force is zero)
  passive_curve: 'spine_model.laws.muscle FIBRE_FORCE_LENGTH_CURVE (OpenSim default FiberForceLengthCurve,
    flagged unverified there): zero at and below the optimal fibre length'
summary:
  n_muscles_osim: 72
  n_included: 72
  excluded: {}
  n_path_points: 186
  point_kinds:
    fixed: 186
  normalised_fibre_length_rest_min: 0.649716
  normalised_fibre_length_rest_min_muscle: digastric_ant
  normalised_fibre_length_rest_max: 1.155972
  normalised_fibre_length_rest_max_muscle: scalenus_ant
  n_fibre_longer_than_optimal: 28
  total_passive_force_rest_N: 37.740455
  muscles_with_passive_force_rest_N:
    digastric_post: 0.267907
    Geniohyoid: 0.399492
    Stylohyoid_Lat: 0.018558
    Stylohyoid_Med: 0.018814
    Omo_hyoid: 4.0e-06
    digastric_post_L: 0.267907
    Geniohyoid_L: 0.399492
    Stylohyoid_Lat_L: 0.018558
    Stylohyoid_Med_L: 0.018814
    Omo_hyoid_L: 4.0e-06
    stern_mast: 5.730407
    stern_mast_L: 5.730407
    cleid_mast: 2.488287
    cleid_mast_L: 2.488287
    cleid_occ: 0.602986
    cleid_occ_L: 0.602986
    scalenus_ant: 4.408274
    scalenus_ant_L: 4.408274
    scalenus_med: 0.037244
    scalenus_med_L: 0.037244
    trap_cl: 1.349609
    trap_cl_L: 1.349609
    trap_acr: 3.548643
    trap_acr_L: 3.548643
  slack_tendon_at_rest: []
  fibre_below_0.8_optimal_at_rest:
    digastric_ant: 0.649716
    digastric_ant_L: 0.649716
  fibre_above_1.1_optimal_at_rest:
    stern_mast: 1.154393
    stern_mast_L: 1.154393
    cleid_mast: 1.140853
    cleid_mast_L: 1.140853
    scalenus_ant: 1.155972
    scalenus_ant_L: 1.155972
  worst_left_right_asymmetry_m: 0.0012316
  worst_left_right_asymmetry_pair: Geniohyoid
  worst_left_right_asymmetry_point_index: 0
caveats:
- 'Straight lines between points, as in the .osim: two-point muscles (e.g. sternocleidomastoid, splenius,
  semispinalis) may pass through bone or soft tissue in large rotations (not checked); HYOID has no via
  points or wrapping for them.'
- digastric_ant (and _L) is 14 mm long at rest in the .osim (skull point to its cerv1 hyoid point), so
  its fibre sits at 0.65 optimal length, on the steep ascending limb; kept as in the source.
- 'Several tendon slack lengths give a resting fibre length of exactly the optimal one (Mylohyoid_Post
  1.000001, longissi_cap_sklc6 0.9998): consistent with the path lengths evaluated here being those of
  the pose in which the .osim parameters were set.'
- The rigid tendon and the curves of spine_model.laws.muscle are this model's; HYOID simulates compliant
  tendons.
- Shoulder girdle and rib cage are rigid with T1 (as in HYOID).
