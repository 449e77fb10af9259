description: Thoracolumbar bodies (T2-T12, L1-L5, sacrum) and vertebral landmarks of spine_model in the
  model frame of spine_model/model/data/landmarks.csv, registered onto its T1.
generated_by: derivation/thoracolumbar_geometry.py (deterministic; imports derivation/geometry.py)
outputs:
- spine_model/model/data/thoracolumbar_bodies.csv
- spine_model/model/data/thoracolumbar_landmarks.csv
- spine_model/model/data/thoracolumbar_provenance.yaml
sources:
  files:
  - path: reference_sources/myo_sim_MyoTorso/README.md
    sha1: ae08b02e79864b565d1c0f2e043a6206a57bca74
  - path: reference_sources/myo_sim_MyoTorso/torso/assets/myotorso_chain.xml
    sha1: d1f350a575643de86274552f101c2a61e12e97a5
  - path: reference_sources/myo_sim_MyoTorso/torso/assets/myotorso_assets.xml
    sha1: 75726909dd369a28987a610779464b153f840038
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic1_s.stl
    sha1: e00c01f6de4b190b769d20dba4896b865d467f3b
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic2_s.stl
    sha1: 1bf4496fddaf53c0b60b4925809caef73b266fc0
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic3_s.stl
    sha1: 0ee141947f4bd1944e126f10389d7914cb6969a9
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic4_s.stl
    sha1: 830ec6cd7699a949ca6e136928e5d97fef98166c
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic5_s.stl
    sha1: 28467fb3ba1e3c131b9126dc5e20b4b3200d5aac
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic6_s.stl
    sha1: 50da8d5d99410ea46d1ca3f342bd17696362b6cc
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic7_s.stl
    sha1: e62862c4e829eabdfb4b7272f007727a1012da74
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic8_s.stl
    sha1: 8a6f2e2b252e7b04fdf6fd3c1905fc9d9c5ac5e8
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic9_s.stl
    sha1: 86b9b7ee451e6a8db82493fbe7b2e7b8b1543154
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic10_s.stl
    sha1: 1e43a2e9314830d7a23b0c144501a3064bb75b55
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic11_s.stl
    sha1: a56e94fb915ec0bba924e2850faefd6182a7e1cb
  - path: reference_sources/myo_sim_MyoTorso/meshes/thoracic12_s.stl
    sha1: 71d9b95f2ccc58aa4fa6f789e4fc2e911f2e3253
  - path: reference_sources/myo_sim_MyoTorso/meshes/lumbar1.stl
    sha1: c8a5083b7a740fb7ef24a425be674b5ff1c4e2c2
  - path: reference_sources/myo_sim_MyoTorso/meshes/lumbar2.stl
    sha1: 50d1333938a18a8a33a78cd6fb690ae22bd81d70
  - path: reference_sources/myo_sim_MyoTorso/meshes/lumbar3.stl
    sha1: 444915897f76c27e3c9abe2a37977f68e246d091
  - path: reference_sources/myo_sim_MyoTorso/meshes/lumbar4.stl
    sha1: fe5017831691648113596b386e0302f48be099eb
  - path: reference_sources/myo_sim_MyoTorso/meshes/lumbar5.stl
    sha1: 4635614d3d6036d1e3c8e159af37de2175202de8
  - path: reference_sources/myo_sim_MyoTorso/meshes/sacrum.stl
    sha1: 1e39a77ac816211b442ddb91d7c5a6843139459a
  - path: reference_sources/kinematicPassengerModel_Christophy2012_Mortensen/README.md
    sha1: 4c3120947f16f3f96a8473f8775c53a15cc1a69d
  - path: reference_sources/kinematicPassengerModel_Christophy2012_Mortensen/Christophy2012_axialRotationUpd_skeletonOnly.osim
    sha1: 8e5a1e0692b6bf5ee2b570b7a32d9aaf71341e2f
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim
    sha1: 1850e8f892aad97d2921fc5e03c59533a80311af
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/tlspine.vtp
    sha1: 897b06d1551986edbe9465f7eefb383c37ba055d
  - path: notes/literature.md
    sha1: 506a1c7f34145a35ce1eeedbac50682e4430bbb1
  myotorso:
    citation: Walia R et al. (2025) MyoBack, bioRxiv doi:10.1101/2025.03.13.643057; converted from Christophy
      et al. 2012 (Lumbar_C_210)
    commit: 2cef885481677742e4d19adb934b1b7be438cf6a
    licence: Apache-2.0
    contains: 'MJCF tree sacrum (7.486 kg) -> lumbar5..lumbar1 (1.824/1.799/1.670/1.689/1.677 kg) -> torso
      (18.619 kg, ONE RIGID BODY: T1-T12 thoracic1_s..thoracic12_s.stl and the rib cage thorax.stl are
      visual geoms only, no thoracic joints; torso is rigidly attached to lumbar1, i.e. T12-L1 is rigid)
      plus a 0.01 kg Abdomen helper body (ignored); diagonal inertias with inertial quats; lumbar joints
      L5-S1 (3 coordinates) and L4-L5..L1-L2 (slaved by polycoef equalities); 210 muscles (not used here);
      meshes binary STL in m, 212 vertices per vertebra, 192 for the sacrum'
  christophy_osim:
    citation: Christophy M, Faruk Senan NA, Lotz JC, O'Reilly OM (2012) Biomech Model Mechanobiol 11:19-34
    commit: 5096f5537c26d1100a46b8d4362ad5a109c054e9
    contains: 'OpenSim 2.x skeleton (no muscles): ground, pelvis (0 kg), sacrum, lumbar5..lumbar1, torso
      with the same masses, mass centres and inertias as MyoTorso (checked below); display scale_factors
      0.87 on the lumbar and torso VisibleObjects; joint frames differ from MyoTorso (lumbar body orientations
      0 instead of MyoTorso''s euler -0.3/0.2/0.2/0/0.2 rad, other offsets); its .vtp meshes are not in
      the repository'
    equal_to_myotorso:
      L1:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
      L2:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
      L3:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
      L4:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
      L5:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
      sacrum:
        mass_equal: true
        mass_center_equal: true
        inertia_equal: true
    use: 'cross-check of the inertial values only (MyoTorso''s frames are used: its meshes are present
      and were placed with them)'
  hyoid_tlspine:
    contains: 'tlspine.vtp (HYOID 70 kg rigid ''spine'' body): 30 closed shells = T1-T12, L1-L5 (212 vertices
      each), 12 thoracic disc plates (26 vertices) and a 452-vertex sacrum, already in our frame; no masses
      or inertias per vertebra'
    use: our T1 (via derivation/geometry.py) and a cross-check of the curve in HYOID's own pose
  literature:
    file: notes/literature.md
    line: 60
    value: 'Pearsall et al. 1996, Ann Biomed Eng 24:198-210 (abstract): trunk mass per level 1.1 % of
      body mass at T1 rising to 2.6 % at L5; whole trunk 41.6 %'
frames:
  ours: x anterior, y left, z superior; origin = T1 superior end-plate centre (landmarks.csv)
  myotorso_composition: 'body pose = parent pose x (pos, quat or euler), euler = MuJoCo default eulerseq
    xyz (intrinsic) in rad; mesh vertices x geom pos/quat in the body frame. Angles are read as radians:
    myotorso.xml''s compiler tag omits ''angle'' (its scene include is not copied) while the joint ranges
    (e.g. flex_extension -1.35..0.7538) only make sense in rad and myotorso_abdomen.xml states angle="radian".
    The sacrum quat (0.707035 0.707179 0 0, a 90.0117 deg turn about x) maps OpenSim y-up onto MuJoCo
    z-up, so the MuJoCo world has our axes up to the registration'
  composition_check: 'one-off check (not needed to rerun): MuJoCo 4.0.1 mj_forward of the chain (sites,
    includes and classes stripped, compiler angle=radian) puts every mesh vertex within 8e-9 m of this
    script''s composition'
registration:
  method: MyoTorso thoracic1_s.stl (composed into the MuJoCo world) mapped onto our T1 (top shell of HYOID
    tlspine.vtp in our frame, as in derivation/geometry.py) by the least-squares similarity transform
    over the 212 vertex pairs (Umeyama); pairs from iterative closest points, checked one-to-one. p_ours
    = s R p_myotorso + t
  why_similarity: every MyoTorso vertebra mesh is a tlspine.vtp shell scaled by 0.87 (see mesh_identity_vs_tlspine),
    so the scale restores HYOID's size and makes T1 coincide exactly; a rigid fit leaves the size mismatch
    (rigid_only residual below)
  scale: 1.149425
  one_over_scale: 0.8700002
  rotation_about_y_deg: 1.0924
  off_sagittal_rotation_deg: 0.01165
  rotation_matrix:
  - - 0.9998182
    - -4.47314e-06
    - 0.0190655
  - - 5.977549e-07
    - 1.0
    - 0.0002032726
  - - -0.01906551
    - -0.0002032242
    - 0.9998182
  translation_m:
  - 0.1201603
  - 2.780815e-07
  - -0.5622377
  residual_max_m: 1.03e-06
  residual_rms_m: 3.42e-07
  rigid_only_residual_max_m: 0.00697
  rigid_only_residual_rms_m: 0.00306
  t1_landmarks_recomputed_vs_landmarks_csv_max_m: 9.84e-07
  mesh_identity_vs_tlspine:
    T1:
      scale: 1.0
      max_residual_m: 1.03161e-06
      bijective: true
    T2:
      scale: 1.0
      max_residual_m: 1.40733e-06
      bijective: true
    T3:
      scale: 1.0
      max_residual_m: 1.38211e-06
      bijective: true
    T4:
      scale: 1.0
      max_residual_m: 1.37477e-06
      bijective: true
    T5:
      scale: 1.0
      max_residual_m: 1.42368e-06
      bijective: true
    T6:
      scale: 1.0
      max_residual_m: 1.02484e-06
      bijective: true
    T7:
      scale: 1.0
      max_residual_m: 1.39961e-06
      bijective: true
    T8:
      scale: 1.0
      max_residual_m: 1.02052e-06
      bijective: true
    T9:
      scale: 1.0
      max_residual_m: 1.35336e-06
      bijective: true
    T10:
      scale: 1.0
      max_residual_m: 1.01642e-06
      bijective: true
    T11:
      scale: 0.999999
      max_residual_m: 1.01826e-06
      bijective: true
    T12:
      scale: 1.0
      max_residual_m: 1.00812e-06
      bijective: true
    L1:
      scale: 1.0
      max_residual_m: 1.39025e-06
      bijective: true
    L2:
      scale: 0.999999
      max_residual_m: 1.3467e-06
      bijective: true
    L3:
      scale: 1.0
      max_residual_m: 1.43554e-06
      bijective: true
    L4:
      scale: 1.0
      max_residual_m: 1.41086e-06
      bijective: true
    L5:
      scale: 1.0
      max_residual_m: 1.36292e-06
      bijective: true
bodies:
  L1-L5, sacrum: 'MyoTorso inertials (myotorso_chain.xml lines cited per row): mass as given, CG = inertial
    pos composed and registered (scaled 1/0.87 with the skeleton), inertia = diaginertia rotated by the
    inertial quat and the body orientation, NOT scaled. They look like trunk-slice values (soft tissue
    included), not bone: the CGs lie anterior of the vertebral body (lumbar_results) and the largest principal
    moment equals the sum of the other two within 0.6 % (planar slices). Where Christophy''s numbers come
    from is not stated in the source files'
  sacrum: MyoTorso sacrum 7.486 kg at the sacrum frame origin (about 12 cm anterior of the sacrum bone);
    the Christophy pelvis body has 0 kg, so pelvis / iliac mass is lumped into the sacrum (inferred from
    the 0 kg pelvis and the CG location; not documented)
  T2-T12: 'ASSUMPTION (no per-vertebra source data): see the rows'' *_source texts and thoracic_assumption
    below'
  symmetry: symmetrised with derivation.geometry.symmetrise (mid-sagittal points and CGs y = 0, Ixy =
    Iyz = 0); largest change 1.499 mm
lumbar_results:
  cg_minus_vertebra_mesh_centroid_m:
    L1:
    - 0.05101
    - 2.516e-08
    - 0.01286
    L2:
    - 0.03801
    - 2.051e-08
    - 0.00504
    L3:
    - 0.02622
    - 1.547e-08
    - -7.769e-05
    L4:
    - 0.02744
    - 1.803e-08
    - -0.004756
    L5:
    - 0.06332
    - 4.55e-08
    - -0.02103
  principal_moment_largest_minus_sum_of_others:
    L1:
      largest_minus_sum_of_others_kgm2: 1.73e-18
      relative: 9.9e-17
    L2:
      largest_minus_sum_of_others_kgm2: 1.73e-18
      relative: 1.03e-16
    L3:
      largest_minus_sum_of_others_kgm2: -9.0e-05
      relative: -0.0056
    L4:
      largest_minus_sum_of_others_kgm2: 0.0
      relative: 0.0
    L5:
      largest_minus_sum_of_others_kgm2: 0.0
      relative: 0.0
    sacrum:
      largest_minus_sum_of_others_kgm2: -0.025
      relative: -0.312
  source_joint_centres_m:
    L1-L2:
    - -0.00299857
    - 1.24055e-07
    - -0.35132
    L2-L3:
    - 0.00471859
    - 1.41173e-07
    - -0.383906
    L3-L4:
    - 0.013179
    - 1.60618e-07
    - -0.421391
    L4-L5:
    - 0.00823436
    - 1.71392e-07
    - -0.456917
    L5-S1:
    - -0.00261826
    - 1.77646e-07
    - -0.489769
  source_joint_centres_note: 'MyoTorso lumbar joints sit at the child body origins (joint pos 0 0 0):
    lumbar5 = L5-S1 ... lumbar1 = L1-L2, registered into our frame; T12-L1 and all thoracic levels have
    no joint in the source (rigid torso)'
thoracic_assumption:
  mass_rule: 'm_i = (M_torso - m_T1) w_i / sum_{T2..T12} w_j, w_k = 1.1 + 1.5 k/16 (% body mass; k = 0
    T1 ... 16 L5): linear interpolation of Pearsall 1996''s two stated end values (only these are in literature.md);
    conserves the MyoTorso torso mass with our T1 (0.7386 kg) included'
  M_torso_kg: 18.619
  weights_percent:
    T1: 1.1
    T2: 1.1938
    T3: 1.2875
    T4: 1.3813
    T5: 1.475
    T6: 1.5688
    T7: 1.6625
    T8: 1.7563
    T9: 1.85
    T10: 1.9438
    T11: 2.0375
    T12: 2.1313
    L1: 2.225
    L2: 2.3188
    L3: 2.4125
    L4: 2.5063
    L5: 2.6
  cg_rule: centroid of the registered vertebra mesh + one common offset d so that m_T1 cg_T1 + sum m_i
    cg_i = M_torso cg_torso (the y part of d set to 0)
  cg_offset_d_m:
  - 0.06208
  - 0.0
  - -0.003951
  torso_cg_ours_m:
  - 0.02336
  - 6.9255e-08
  - -0.16877
  torso_inertia_ours_kgm2:
  - - 0.165
    - 2.388e-08
    - -0.0007348
  - - 2.388e-08
    - 0.125
    - -1.008e-08
  - - -0.0007348
    - -1.008e-08
    - 0.15
  inertia_rule: 'uniform solid of the vertebra mesh scaled to the assumed mass (as for C1-C7, T1). The
    torso inertia cannot be conserved by slices along T1-T12: the slices'' point-mass terms alone exceed
    the torso''s moment about the lateral (y) axis, leaving a negative remainder (torso_inertia_remainder_kgm2)'
  torso_inertia_remainder_kgm2:
  - - 0.01424
    - -3.425e-05
    - -0.002014
  - - -3.425e-05
    - -0.028
    - -0.0003712
  - - -0.002014
    - -0.0003712
    - 0.1475
  torso_inertia_remainder_eigenvalues:
  - -0.028
  - 0.01421
  - 0.1476
  alternative_not_used:
    rule: w_k x (MyoTorso L5 mass / 2.6 %) = w_k x 70.15 kg (treats Christophy's L5 as Pearsall's 2.6
      %); gives T2..T12 0.84-1.50 kg, 13.6 kg for T1-T12 instead of the torso's 18.6 kg
    masses_kg:
      T2: 0.8375
      T3: 0.9032
      T4: 0.969
      T5: 1.035
      T6: 1.101
      T7: 1.166
      T8: 1.232
      T9: 1.298
      T10: 1.364
      T11: 1.429
      T12: 1.495
  consequences: T12 (assumed) is heavier than L1 (source); the thoracic inertias are bone-shaped (about
    1e-4..1e-3 kg m^2) while the lumbar ones are trunk slices (5e-3..1.8e-2 kg m^2)
landmark_methods:
  vertebrae: 'derivation/geometry.py functions on the y = 0 section of each registered mesh: split_anterior_posterior
    (body / arch loops), vertebral_body_landmarks (diagonal rim extremes, end-plate centre = rim midpoint,
    posterior_wall_superior), posterior_arch_landmarks (lamina and spinous points)'
  sacrum: 'largest y = 0 section loop of sacrum.stl: S1 anterior-superior rim max(x+z), posterior-superior
    rim max(z-x), end-plate centre = midpoint. The coarse mesh''s top outline runs from the dorsal surface
    (no sacral canal at y = 0) to an anterior tip 2-3 cm in front of L5, so the midpoint lies anterior
    of L5; endplate_superior_below_L5 = foot of the perpendicular from L5''s endplate_inferior_centre
    on that line (for an L5-S1 disc)'
  facets: contact patches of neighbouring registered meshes, T1-T2 ... L4-L5 (see facets below)
  not_derived: 'L5 facet_inferior_* and sacrum facet_superior_* (L5-S1: sacrum.stl has no superior articular
    processes, see facets.L5-S1); T1 facet_inferior_* are landmarks.csv''s (derivation/geometry.py); sacrum
    inferior / posterior landmarks'
facets:
  method: 'for each joint T1-T2 ... L4-L5 both registered meshes are sampled (derivation.geometry.sample_surface,
    1 mm) in the region x < x_limit, |y| >= 3 mm (x_limit = the more posterior of the upper''s body_posterior_inferior
    and the lower''s body_posterior_superior x minus 3 mm); the signed distance of each sample to the
    OTHER mesh is computed exactly (closest point on the triangles; negative inside, ray-parity majority
    of three directions). Per side (sign of y) a mesh''s contact patch = its samples with signed distance
    <= max(0, d_min) + 1.5 mm, d_min = the side''s smallest signed distance (the meshes interpenetrate
    at most levels, d_min < 0; where they do not, the band starts at the closest approach). facet_inferior_<side>
    (upper) and facet_superior_<side> (lower) = area-weighted patch centroids; facet_superior_normal_<side>
    = normal of the area-weighted least-squares plane of the lower patch, signed as the lower mesh''s
    mean outward normal over the patch (out of the lower''s superior articular surface, towards the upper
    vertebra: the cervical convention of landmarks.csv and definition.facet_definitions, whose contact
    axis z is this normal). Then symmetrised (derivation.geometry.symmetrise: points mirrored, normals
    mirrored as directions)'
  thresholds:
    band_m: 0.0015
    min_abs_y_m: 0.003
    posterior_margin_m: 0.003
    search_radius_m: 0.008
    sampling_m: 0.001
    orientation_probe_step_m: 0.002
  threshold_choice:
    band: '1.5 mm, the band of derivation.geometry.facets_by_contact (C1-C2). The data offer no natural
      value: the patch area grows about linearly with the band from 0.5 to 4 mm at every level (the coarse
      meshes meet at shallow angles; found in a sweep, not recomputed here); band_sensitivity gives the
      change of normals and centres for 1.0 and 2.0 mm'
    min_abs_y: '3 mm only splits left / right: the smallest |y| of any patch sample is 5.9 mm (no mid-line
      contact of laminae or spinous processes within the band)'
    posterior_margin: '3 mm: without it the end-plate (disc) contacts of T1-T2, T6-T7, T9-T10, T10-T11
      enter the band, reaching at most 1.1 mm behind the rim (T7 at T6-T7; found with the x bound removed,
      not recomputed here); the facet patches end at least 3.2 mm behind x_limit, i.e. 6.2 mm behind the
      rim'
    search_radius: '8 mm: samples farther from the other mesh are not evaluated (taken as outside; the
      derivation raises if an evaluated sample is more than 6 mm inside; deepest 4.1 mm)'
  angle_definitions: 'from the left normal n (right = mirror image): inclination_from_transverse = arccos|n_z|
    (angle of the facet plane to the transverse plane; White & Panjabi''s first rotation, about the mediolateral
    axis); transverse_from_coronal = atan(|n_y| / |n_x|) (angle of the plane''s horizontal trace to the
    coronal plane, White & Panjabi''s second rotation), + when the superior facet faces laterally, - medially;
    sagittal_trace_from_horizontal = atan(|n_x| / |n_z|) (trace in the sagittal plane); faces = signs
    of n_x, n_y (lateral / medial), n_z'
  textbook_comparison:
    textbook: 'commonly cited values (White & Panjabi, Clinical Biomechanics of the Spine; given in the
      task, no source in shared/): thoracic about 60 deg to the transverse and 20 deg to the coronal plane,
      superior facets facing posteriorly, slightly superiorly and laterally; lumbar about 90 deg to the
      transverse and 45 deg to the coronal plane, superior facets facing medially and posteriorly'
    this_model:
      T1-T2 ... T8-T9:
        inclination_from_transverse_deg:
        - 37.2
        - 58.5
        transverse_from_coronal_deg:
        - -54.5
        - -42.1
        faces:
        - posterior-medial-superior
      T9-T10 ... T11-T12:
        inclination_from_transverse_deg:
        - 68.4
        - 82.9
        transverse_from_coronal_deg:
        - -67.7
        - -65.4
        faces:
        - posterior-medial-superior
      T12-L1 ... L4-L5:
        inclination_from_transverse_deg:
        - 62.6
        - 75.8
        transverse_from_coronal_deg:
        - -69.5
        - -57.8
        faces:
        - posterior-medial-superior
    reading: 'every superior facet here faces posteriorly, MEDIALLY and superiorly. T1-T2 ... T8-T9: less
      steep than 60 deg and turned 42-54 deg from the coronal plane with the opposite (medial) sense (in
      the 212-vertex meshes the upper''s inferior processes sit posteromedial of the lower''s superior
      ones, not behind them); T9-T10 ... T11-T12 are already lumbar-like (an early thoracolumbar transition).
      T12-L1 ... L4-L5: medial-facing as in anatomy, less steep than vertical and more sagittal than 45
      deg'
  T1-T2: 'T1''s facet_inferior_* are landmarks.csv''s (derivation/geometry.py: exposed down-facing surface
    in the articular-pillar box) and are not rewritten here; they lie 14.0 mm from T2''s superior facets
    (the cervical C2-C3 ... C7-T1 pairs of geometry_provenance.yaml are 8-13 mm apart). T1''s contact
    patch with T2 (per_joint.T1-T2.t1_facet_inferior) lies 14.0 mm from landmarks.csv''s T1 facet_inferior_left
    and 0.4 mm from T2''s facet_superior_left'
  L5-S1:
    result: 'not derived: sacrum.stl (192 vertices) has no superior articular processes; its top is one
      transverse ridge and L5''s inferior articular processes do not come within 5.4 mm of it; the contact-patch
      rule would put the ''facet'' on the block''s top (rejected_patch_left)'
    min_signed_distance_L5_to_sacrum_m:
      left: 0.0053564
      right: 0.0056443
    sacrum_top_z_m: -0.48849
    L5_lowest_z_m: -0.48795
    sacrum_top_vertices:
      count: 4
      x_range_m:
      - -0.021152
      - -0.0129
      y_range_m:
      - -0.048098
      - 0.047851
    rejected_patch_left:
      superior_m:
      - -0.020032
      - 0.01612
      - -0.48911
      inferior_m:
      - -0.022764
      - 0.013869
      - -0.48332
      normal:
      - -0.47198
      - -0.37289
      - 0.79887
      angles:
        inclination_from_transverse_deg: 36.978
        transverse_from_coronal_deg: -38.311
        sagittal_trace_from_horizontal_deg: 30.575
        faces: posterior-medial-superior
  symmetrisation_change:
    points_m: 0.001865
    normals_deg: 4.2
    note: the T1-T5 meshes are not mirror images (e.g. T4-T5 d_min left / right 1.95 / -0.07 mm); from
      T5-T6 down both sides agree
  orientation_checks: 'sides.<side>.lower_departure_rate_along_normal and upper_approach_rate_along_normal:
    mean over the lower patch samples of the change of the signed distance to the lower (resp. minus that
    to the upper) mesh per unit step along the symmetrised normal (+-2 mm); both > 0: n leaves the lower
    vertebra and approaches the upper one. normal_dot_gap_m = n . (upper facet centre - lower facet centre),
    slightly negative where the meshes interpenetrate deeply (the upper patch then lies inside the lower)'
  per_joint:
    T1-T2:
      gap_m: 0.01403
      normal_dot_gap_m: 0.0002533
      inclination_from_transverse_deg: 44.18
      transverse_from_coronal_deg: -54.46
      sagittal_trace_from_horizontal_deg: 29.46
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 606
          n_samples_lower: 835
          area_upper_m2: 0.0001208
          area_lower_m2: 0.0001151
          min_signed_distance_upper_to_lower_m: -0.001703
          min_signed_distance_lower_to_upper_m: -0.001333
          raw_gap_m: 0.0002717
          plane_flatness_lower: 0.08059
          lsq_vs_mean_outward_normal_deg: 2.141
          lower_vs_upper_plane_deg: 1.523
          symmetrised_vs_raw_normal_deg: 1.018
          upper_approach_rate_along_normal: 0.5833
          lower_departure_rate_along_normal: 0.7395
        right:
          n_samples_upper: 442
          n_samples_lower: 672
          area_upper_m2: 9.638e-05
          area_lower_m2: 9.423e-05
          min_signed_distance_upper_to_lower_m: -0.001029
          min_signed_distance_lower_to_upper_m: -0.001048
          raw_gap_m: 0.0004875
          plane_flatness_lower: 0.08563
          lsq_vs_mean_outward_normal_deg: 3.816
          lower_vs_upper_plane_deg: 2.308
          symmetrised_vs_raw_normal_deg: 1.018
          upper_approach_rate_along_normal: 0.6594
          lower_departure_rate_along_normal: 0.7647
      band_sensitivity:
        band_1mm:
          normal_change_deg: 0.811
          centre_shift_m: 0.000291
        band_2mm:
          normal_change_deg: 0.607
          centre_shift_m: 0.00028
      t1_facet_inferior:
        used: landmarks.csv T1 facet_inferior_left/right (derivation/geometry.py, exposed down-facing
          surface |n_z| >= 0.5 in the articular-pillar box)
        landmarks_csv_left_m:
        - -0.021165
        - 0.017041
        - -0.0037244
        contact_patch_left_m:
        - -0.030298
        - 0.01177
        - -0.012941
        contact_patch_minus_landmarks_csv_m: 0.014006
        gap_with_contact_patch_m: 0.0003708
    T2-T3:
      gap_m: 0.0008476
      normal_dot_gap_m: 0.0007
      inclination_from_transverse_deg: 37.18
      transverse_from_coronal_deg: -50.76
      sagittal_trace_from_horizontal_deg: 25.63
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 250
          n_samples_lower: 335
          area_upper_m2: 5.573e-05
          area_lower_m2: 5.83e-05
          min_signed_distance_upper_to_lower_m: -0.001038
          min_signed_distance_lower_to_upper_m: -0.0009876
          raw_gap_m: 0.0008256
          plane_flatness_lower: 0.08732
          lsq_vs_mean_outward_normal_deg: 4.719
          lower_vs_upper_plane_deg: 2.035
          symmetrised_vs_raw_normal_deg: 0.2389
          upper_approach_rate_along_normal: 0.693
          lower_departure_rate_along_normal: 0.8729
        right:
          n_samples_upper: 248
          n_samples_lower: 328
          area_upper_m2: 5.54e-05
          area_lower_m2: 5.719e-05
          min_signed_distance_upper_to_lower_m: -0.001012
          min_signed_distance_lower_to_upper_m: -0.0009802
          raw_gap_m: 0.0008697
          plane_flatness_lower: 0.09008
          lsq_vs_mean_outward_normal_deg: 4.463
          lower_vs_upper_plane_deg: 1.523
          symmetrised_vs_raw_normal_deg: 0.2389
          upper_approach_rate_along_normal: 0.6951
          lower_departure_rate_along_normal: 0.875
      band_sensitivity:
        band_1mm:
          normal_change_deg: 2.78
          centre_shift_m: 0.000352
        band_2mm:
          normal_change_deg: 1.77
          centre_shift_m: 0.000268
    T3-T4:
      gap_m: 0.001282
      normal_dot_gap_m: 0.001159
      inclination_from_transverse_deg: 38.0
      transverse_from_coronal_deg: -42.13
      sagittal_trace_from_horizontal_deg: 30.09
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 159
          n_samples_lower: 218
          area_upper_m2: 3.532e-05
          area_lower_m2: 4.04e-05
          min_signed_distance_upper_to_lower_m: -0.0001381
          min_signed_distance_lower_to_upper_m: -9.822e-05
          raw_gap_m: 0.001113
          plane_flatness_lower: 0.09533
          lsq_vs_mean_outward_normal_deg: 5.016
          lower_vs_upper_plane_deg: 6.79
          symmetrised_vs_raw_normal_deg: 3.927
          upper_approach_rate_along_normal: 0.7472
          lower_departure_rate_along_normal: 0.899
        right:
          n_samples_upper: 79
          n_samples_lower: 108
          area_upper_m2: 1.727e-05
          area_lower_m2: 2.103e-05
          min_signed_distance_upper_to_lower_m: 0.0002466
          min_signed_distance_lower_to_upper_m: 0.000259
          raw_gap_m: 0.001462
          plane_flatness_lower: 0.1015
          lsq_vs_mean_outward_normal_deg: 1.899
          lower_vs_upper_plane_deg: 5.742
          symmetrised_vs_raw_normal_deg: 3.927
          upper_approach_rate_along_normal: 0.7938
          lower_departure_rate_along_normal: 0.8665
      band_sensitivity:
        band_1mm:
          normal_change_deg: 12.6
          centre_shift_m: 0.00066
        band_2mm:
          normal_change_deg: 5.28
          centre_shift_m: 0.00111
    T4-T5:
      gap_m: 0.002061
      normal_dot_gap_m: 0.002057
      inclination_from_transverse_deg: 49.13
      transverse_from_coronal_deg: -51.67
      sagittal_trace_from_horizontal_deg: 35.63
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 241
          n_samples_lower: 392
          area_upper_m2: 5.524e-05
          area_lower_m2: 6.544e-05
          min_signed_distance_upper_to_lower_m: 0.001946
          min_signed_distance_lower_to_upper_m: 0.001914
          raw_gap_m: 0.003119
          plane_flatness_lower: 0.09358
          lsq_vs_mean_outward_normal_deg: 3.13
          lower_vs_upper_plane_deg: 2.579
          symmetrised_vs_raw_normal_deg: 4.2
          upper_approach_rate_along_normal: 0.8675
          lower_departure_rate_along_normal: 0.8095
        right:
          n_samples_upper: 142
          n_samples_lower: 220
          area_upper_m2: 3.367e-05
          area_lower_m2: 3.77e-05
          min_signed_distance_upper_to_lower_m: -6.679e-05
          min_signed_distance_lower_to_upper_m: -0.0001122
          raw_gap_m: 0.001005
          plane_flatness_lower: 0.01414
          lsq_vs_mean_outward_normal_deg: 2.558
          lower_vs_upper_plane_deg: 11.6
          symmetrised_vs_raw_normal_deg: 4.2
          upper_approach_rate_along_normal: 0.776
          lower_departure_rate_along_normal: 0.9083
      band_sensitivity:
        band_1mm:
          normal_change_deg: 2.57
          centre_shift_m: 0.000553
        band_2mm:
          normal_change_deg: 1.48
          centre_shift_m: 0.000445
    T5-T6:
      gap_m: 0.0001866
      normal_dot_gap_m: -1.069e-05
      inclination_from_transverse_deg: 41.96
      transverse_from_coronal_deg: -52.81
      sagittal_trace_from_horizontal_deg: 28.52
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 533
          n_samples_lower: 627
          area_upper_m2: 0.0001194
          area_lower_m2: 0.0001081
          min_signed_distance_upper_to_lower_m: -0.002408
          min_signed_distance_lower_to_upper_m: -0.002024
          raw_gap_m: 0.0001866
          plane_flatness_lower: 0.06247
          lsq_vs_mean_outward_normal_deg: 3.108
          lower_vs_upper_plane_deg: 2.886
          symmetrised_vs_raw_normal_deg: 3.701e-05
          upper_approach_rate_along_normal: 0.5908
          lower_departure_rate_along_normal: 0.8268
        right:
          n_samples_upper: 533
          n_samples_lower: 627
          area_upper_m2: 0.0001194
          area_lower_m2: 0.0001081
          min_signed_distance_upper_to_lower_m: -0.002408
          min_signed_distance_lower_to_upper_m: -0.002024
          raw_gap_m: 0.0001866
          plane_flatness_lower: 0.06247
          lsq_vs_mean_outward_normal_deg: 3.108
          lower_vs_upper_plane_deg: 2.886
          symmetrised_vs_raw_normal_deg: 3.699e-05
          upper_approach_rate_along_normal: 0.5923
          lower_departure_rate_along_normal: 0.8256
      band_sensitivity:
        band_1mm:
          normal_change_deg: 1.26
          centre_shift_m: 0.000237
        band_2mm:
          normal_change_deg: 0.91
          centre_shift_m: 0.000286
    T6-T7:
      gap_m: 0.0007345
      normal_dot_gap_m: 0.0007297
      inclination_from_transverse_deg: 58.49
      transverse_from_coronal_deg: -49.38
      sagittal_trace_from_horizontal_deg: 46.72
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 406
          n_samples_lower: 607
          area_upper_m2: 8.828e-05
          area_lower_m2: 8.97e-05
          min_signed_distance_upper_to_lower_m: -0.0006595
          min_signed_distance_lower_to_upper_m: -0.0006864
          raw_gap_m: 0.0007345
          plane_flatness_lower: 0.1127
          lsq_vs_mean_outward_normal_deg: 4.12
          lower_vs_upper_plane_deg: 1.764
          symmetrised_vs_raw_normal_deg: 4.003e-05
          upper_approach_rate_along_normal: 0.7755
          lower_departure_rate_along_normal: 0.8034
        right:
          n_samples_upper: 406
          n_samples_lower: 607
          area_upper_m2: 8.827e-05
          area_lower_m2: 8.97e-05
          min_signed_distance_upper_to_lower_m: -0.0006595
          min_signed_distance_lower_to_upper_m: -0.0006864
          raw_gap_m: 0.0007345
          plane_flatness_lower: 0.1127
          lsq_vs_mean_outward_normal_deg: 4.12
          lower_vs_upper_plane_deg: 1.763
          symmetrised_vs_raw_normal_deg: 4.003e-05
          upper_approach_rate_along_normal: 0.7742
          lower_departure_rate_along_normal: 0.8037
      band_sensitivity:
        band_1mm:
          normal_change_deg: 3.19
          centre_shift_m: 0.000278
        band_2mm:
          normal_change_deg: 1.59
          centre_shift_m: 0.00032
    T7-T8:
      gap_m: 0.00371
      normal_dot_gap_m: 0.003618
      inclination_from_transverse_deg: 42.66
      transverse_from_coronal_deg: -43.34
      sagittal_trace_from_horizontal_deg: 33.83
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 140
          n_samples_lower: 312
          area_upper_m2: 3.17e-05
          area_lower_m2: 5.554e-05
          min_signed_distance_upper_to_lower_m: 0.002498
          min_signed_distance_lower_to_upper_m: 0.002491
          raw_gap_m: 0.00371
          plane_flatness_lower: 0.0577
          lsq_vs_mean_outward_normal_deg: 1.95
          lower_vs_upper_plane_deg: 8.045
          symmetrised_vs_raw_normal_deg: 3.79e-05
          upper_approach_rate_along_normal: 0.8787
          lower_departure_rate_along_normal: 0.8944
        right:
          n_samples_upper: 140
          n_samples_lower: 312
          area_upper_m2: 3.17e-05
          area_lower_m2: 5.554e-05
          min_signed_distance_upper_to_lower_m: 0.002498
          min_signed_distance_lower_to_upper_m: 0.002491
          raw_gap_m: 0.00371
          plane_flatness_lower: 0.0577
          lsq_vs_mean_outward_normal_deg: 1.95
          lower_vs_upper_plane_deg: 8.045
          symmetrised_vs_raw_normal_deg: 3.789e-05
          upper_approach_rate_along_normal: 0.8787
          lower_departure_rate_along_normal: 0.8944
      band_sensitivity:
        band_1mm:
          normal_change_deg: 2.72
          centre_shift_m: 0.000581
        band_2mm:
          normal_change_deg: 1.67
          centre_shift_m: 0.000554
    T8-T9:
      gap_m: 0.0003411
      normal_dot_gap_m: 0.0002768
      inclination_from_transverse_deg: 47.71
      transverse_from_coronal_deg: -52.74
      sagittal_trace_from_horizontal_deg: 33.64
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 424
          n_samples_lower: 542
          area_upper_m2: 0.0001039
          area_lower_m2: 9.325e-05
          min_signed_distance_upper_to_lower_m: -0.001549
          min_signed_distance_lower_to_upper_m: -0.001409
          raw_gap_m: 0.0003411
          plane_flatness_lower: 0.09539
          lsq_vs_mean_outward_normal_deg: 3.164
          lower_vs_upper_plane_deg: 1.678
          symmetrised_vs_raw_normal_deg: 3.83e-05
          upper_approach_rate_along_normal: 0.5709
          lower_departure_rate_along_normal: 0.8089
        right:
          n_samples_upper: 424
          n_samples_lower: 542
          area_upper_m2: 0.0001039
          area_lower_m2: 9.325e-05
          min_signed_distance_upper_to_lower_m: -0.001549
          min_signed_distance_lower_to_upper_m: -0.001409
          raw_gap_m: 0.0003411
          plane_flatness_lower: 0.09539
          lsq_vs_mean_outward_normal_deg: 3.164
          lower_vs_upper_plane_deg: 1.678
          symmetrised_vs_raw_normal_deg: 3.83e-05
          upper_approach_rate_along_normal: 0.5709
          lower_departure_rate_along_normal: 0.8089
      band_sensitivity:
        band_1mm:
          normal_change_deg: 0.807
          centre_shift_m: 0.000272
        band_2mm:
          normal_change_deg: 0.596
          centre_shift_m: 0.00024
    T9-T10:
      gap_m: 0.0007249
      normal_dot_gap_m: 0.0006652
      inclination_from_transverse_deg: 68.39
      transverse_from_coronal_deg: -65.38
      sagittal_trace_from_horizontal_deg: 46.44
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 434
          n_samples_lower: 496
          area_upper_m2: 9.288e-05
          area_lower_m2: 9.313e-05
          min_signed_distance_upper_to_lower_m: -0.0008127
          min_signed_distance_lower_to_upper_m: -0.0005047
          raw_gap_m: 0.0007249
          plane_flatness_lower: 0.1234
          lsq_vs_mean_outward_normal_deg: 12.29
          lower_vs_upper_plane_deg: 13.67
          symmetrised_vs_raw_normal_deg: 0.0003285
          upper_approach_rate_along_normal: 0.594
          lower_departure_rate_along_normal: 0.7554
        right:
          n_samples_upper: 434
          n_samples_lower: 496
          area_upper_m2: 9.288e-05
          area_lower_m2: 9.313e-05
          min_signed_distance_upper_to_lower_m: -0.0008127
          min_signed_distance_lower_to_upper_m: -0.0005047
          raw_gap_m: 0.0007249
          plane_flatness_lower: 0.1234
          lsq_vs_mean_outward_normal_deg: 12.29
          lower_vs_upper_plane_deg: 13.67
          symmetrised_vs_raw_normal_deg: 0.0003285
          upper_approach_rate_along_normal: 0.594
          lower_departure_rate_along_normal: 0.7554
      band_sensitivity:
        band_1mm:
          normal_change_deg: 12.1
          centre_shift_m: 0.00148
        band_2mm:
          normal_change_deg: 3.57
          centre_shift_m: 0.00046
    T10-T11:
      gap_m: 0.00111
      normal_dot_gap_m: 0.0007269
      inclination_from_transverse_deg: 82.94
      transverse_from_coronal_deg: -66.47
      sagittal_trace_from_horizontal_deg: 72.76
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 438
          n_samples_lower: 602
          area_upper_m2: 8.43e-05
          area_lower_m2: 9.873e-05
          min_signed_distance_upper_to_lower_m: -0.0001745
          min_signed_distance_lower_to_upper_m: -0.0001966
          raw_gap_m: 0.00111
          plane_flatness_lower: 0.04335
          lsq_vs_mean_outward_normal_deg: 7.812
          lower_vs_upper_plane_deg: 0.3089
          symmetrised_vs_raw_normal_deg: 0.0001643
          upper_approach_rate_along_normal: 0.6409
          lower_departure_rate_along_normal: 0.5514
        right:
          n_samples_upper: 438
          n_samples_lower: 602
          area_upper_m2: 8.43e-05
          area_lower_m2: 9.873e-05
          min_signed_distance_upper_to_lower_m: -0.0001745
          min_signed_distance_lower_to_upper_m: -0.0001966
          raw_gap_m: 0.00111
          plane_flatness_lower: 0.04336
          lsq_vs_mean_outward_normal_deg: 7.812
          lower_vs_upper_plane_deg: 0.309
          symmetrised_vs_raw_normal_deg: 0.0001643
          upper_approach_rate_along_normal: 0.6354
          lower_departure_rate_along_normal: 0.5481
      band_sensitivity:
        band_1mm:
          normal_change_deg: 1.35
          centre_shift_m: 0.00036
        band_2mm:
          normal_change_deg: 1.28
          centre_shift_m: 0.000322
    T11-T12:
      gap_m: 0.002342
      normal_dot_gap_m: 0.002022
      inclination_from_transverse_deg: 82.49
      transverse_from_coronal_deg: -67.73
      sagittal_trace_from_horizontal_deg: 70.82
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 192
          n_samples_lower: 259
          area_upper_m2: 3.856e-05
          area_lower_m2: 4.5e-05
          min_signed_distance_upper_to_lower_m: 0.001073
          min_signed_distance_lower_to_upper_m: 0.001109
          raw_gap_m: 0.002342
          plane_flatness_lower: 0.03073
          lsq_vs_mean_outward_normal_deg: 6.726
          lower_vs_upper_plane_deg: 1.155
          symmetrised_vs_raw_normal_deg: 0.0003184
          upper_approach_rate_along_normal: 0.8168
          lower_departure_rate_along_normal: 0.5758
        right:
          n_samples_upper: 192
          n_samples_lower: 259
          area_upper_m2: 3.856e-05
          area_lower_m2: 4.5e-05
          min_signed_distance_upper_to_lower_m: 0.001073
          min_signed_distance_lower_to_upper_m: 0.001109
          raw_gap_m: 0.002342
          plane_flatness_lower: 0.03073
          lsq_vs_mean_outward_normal_deg: 6.726
          lower_vs_upper_plane_deg: 1.155
          symmetrised_vs_raw_normal_deg: 0.0003184
          upper_approach_rate_along_normal: 0.8168
          lower_departure_rate_along_normal: 0.5758
      band_sensitivity:
        band_1mm:
          normal_change_deg: 2.76
          centre_shift_m: 0.000394
        band_2mm:
          normal_change_deg: 1.25
          centre_shift_m: 0.000529
    T12-L1:
      gap_m: 0.0006552
      normal_dot_gap_m: 0.0005502
      inclination_from_transverse_deg: 69.25
      transverse_from_coronal_deg: -58.09
      sagittal_trace_from_horizontal_deg: 54.36
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 454
          n_samples_lower: 480
          area_upper_m2: 8.464e-05
          area_lower_m2: 8.501e-05
          min_signed_distance_upper_to_lower_m: -0.001038
          min_signed_distance_lower_to_upper_m: -0.0005187
          raw_gap_m: 0.0006552
          plane_flatness_lower: 0.1456
          lsq_vs_mean_outward_normal_deg: 9.686
          lower_vs_upper_plane_deg: 24.07
          symmetrised_vs_raw_normal_deg: 4.038e-05
          upper_approach_rate_along_normal: 0.5752
          lower_departure_rate_along_normal: 0.867
        right:
          n_samples_upper: 454
          n_samples_lower: 480
          area_upper_m2: 8.464e-05
          area_lower_m2: 8.501e-05
          min_signed_distance_upper_to_lower_m: -0.001038
          min_signed_distance_lower_to_upper_m: -0.0005187
          raw_gap_m: 0.0006552
          plane_flatness_lower: 0.1456
          lsq_vs_mean_outward_normal_deg: 9.686
          lower_vs_upper_plane_deg: 24.07
          symmetrised_vs_raw_normal_deg: 4.038e-05
          upper_approach_rate_along_normal: 0.5752
          lower_departure_rate_along_normal: 0.867
      band_sensitivity:
        band_1mm:
          normal_change_deg: 6.69
          centre_shift_m: 0.000798
        band_2mm:
          normal_change_deg: 2.23
          centre_shift_m: 0.000677
    L1-L2:
      gap_m: 0.0004874
      normal_dot_gap_m: 0.0004702
      inclination_from_transverse_deg: 70.9
      transverse_from_coronal_deg: -69.49
      sagittal_trace_from_horizontal_deg: 45.34
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 389
          n_samples_lower: 442
          area_upper_m2: 8.64e-05
          area_lower_m2: 8.227e-05
          min_signed_distance_upper_to_lower_m: -0.0008705
          min_signed_distance_lower_to_upper_m: -0.0007219
          raw_gap_m: 0.0004874
          plane_flatness_lower: 0.02611
          lsq_vs_mean_outward_normal_deg: 5.654
          lower_vs_upper_plane_deg: 10.34
          symmetrised_vs_raw_normal_deg: 4.024e-05
          upper_approach_rate_along_normal: 0.6133
          lower_departure_rate_along_normal: 0.8916
        right:
          n_samples_upper: 389
          n_samples_lower: 442
          area_upper_m2: 8.64e-05
          area_lower_m2: 8.227e-05
          min_signed_distance_upper_to_lower_m: -0.0008705
          min_signed_distance_lower_to_upper_m: -0.0007219
          raw_gap_m: 0.0004874
          plane_flatness_lower: 0.02611
          lsq_vs_mean_outward_normal_deg: 5.654
          lower_vs_upper_plane_deg: 10.34
          symmetrised_vs_raw_normal_deg: 4.024e-05
          upper_approach_rate_along_normal: 0.6133
          lower_departure_rate_along_normal: 0.8916
      band_sensitivity:
        band_1mm:
          normal_change_deg: 0.867
          centre_shift_m: 0.000358
        band_2mm:
          normal_change_deg: 2.99
          centre_shift_m: 0.000727
    L2-L3:
      gap_m: 0.0006331
      normal_dot_gap_m: 0.0004753
      inclination_from_transverse_deg: 75.78
      transverse_from_coronal_deg: -67.66
      sagittal_trace_from_horizontal_deg: 56.31
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 431
          n_samples_lower: 527
          area_upper_m2: 9.37e-05
          area_lower_m2: 9.64e-05
          min_signed_distance_upper_to_lower_m: -0.0007402
          min_signed_distance_lower_to_upper_m: -0.000624
          raw_gap_m: 0.0006331
          plane_flatness_lower: 0.0275
          lsq_vs_mean_outward_normal_deg: 8.54
          lower_vs_upper_plane_deg: 8.252
          symmetrised_vs_raw_normal_deg: 4.04e-05
          upper_approach_rate_along_normal: 0.6081
          lower_departure_rate_along_normal: 0.8758
        right:
          n_samples_upper: 431
          n_samples_lower: 527
          area_upper_m2: 9.37e-05
          area_lower_m2: 9.64e-05
          min_signed_distance_upper_to_lower_m: -0.0007402
          min_signed_distance_lower_to_upper_m: -0.000624
          raw_gap_m: 0.0006331
          plane_flatness_lower: 0.0275
          lsq_vs_mean_outward_normal_deg: 8.54
          lower_vs_upper_plane_deg: 8.252
          symmetrised_vs_raw_normal_deg: 4.04e-05
          upper_approach_rate_along_normal: 0.6081
          lower_departure_rate_along_normal: 0.8758
      band_sensitivity:
        band_1mm:
          normal_change_deg: 3.79
          centre_shift_m: 0.000822
        band_2mm:
          normal_change_deg: 2.45
          centre_shift_m: 0.000853
    L3-L4:
      gap_m: 0.0008981
      normal_dot_gap_m: -0.0007032
      inclination_from_transverse_deg: 66.97
      transverse_from_coronal_deg: -57.83
      sagittal_trace_from_horizontal_deg: 51.4
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 1251
          n_samples_lower: 1091
          area_upper_m2: 0.0002646
          area_lower_m2: 0.0002052
          min_signed_distance_upper_to_lower_m: -0.004103
          min_signed_distance_lower_to_upper_m: -0.002449
          raw_gap_m: 0.0008981
          plane_flatness_lower: 0.07698
          lsq_vs_mean_outward_normal_deg: 3.992
          lower_vs_upper_plane_deg: 15.33
          symmetrised_vs_raw_normal_deg: 4.034e-05
          upper_approach_rate_along_normal: 0.4371
          lower_departure_rate_along_normal: 0.8202
        right:
          n_samples_upper: 1251
          n_samples_lower: 1091
          area_upper_m2: 0.0002646
          area_lower_m2: 0.0002052
          min_signed_distance_upper_to_lower_m: -0.004103
          min_signed_distance_lower_to_upper_m: -0.002449
          raw_gap_m: 0.0008981
          plane_flatness_lower: 0.07698
          lsq_vs_mean_outward_normal_deg: 3.992
          lower_vs_upper_plane_deg: 15.33
          symmetrised_vs_raw_normal_deg: 4.034e-05
          upper_approach_rate_along_normal: 0.4505
          lower_departure_rate_along_normal: 0.8232
      band_sensitivity:
        band_1mm:
          normal_change_deg: 1.95
          centre_shift_m: 0.000362
        band_2mm:
          normal_change_deg: 1.19
          centre_shift_m: 0.000305
    L4-L5:
      gap_m: 0.0005282
      normal_dot_gap_m: -0.0003325
      inclination_from_transverse_deg: 62.63
      transverse_from_coronal_deg: -64.98
      sagittal_trace_from_horizontal_deg: 39.24
      faces: posterior-medial-superior
      sides:
        left:
          n_samples_upper: 949
          n_samples_lower: 910
          area_upper_m2: 0.0002073
          area_lower_m2: 0.0001636
          min_signed_distance_upper_to_lower_m: -0.002666
          min_signed_distance_lower_to_upper_m: -0.001883
          raw_gap_m: 0.0005282
          plane_flatness_lower: 0.07363
          lsq_vs_mean_outward_normal_deg: 6.21
          lower_vs_upper_plane_deg: 15.22
          symmetrised_vs_raw_normal_deg: 3.974e-05
          upper_approach_rate_along_normal: 0.4947
          lower_departure_rate_along_normal: 0.8509
        right:
          n_samples_upper: 949
          n_samples_lower: 910
          area_upper_m2: 0.0002073
          area_lower_m2: 0.0001636
          min_signed_distance_upper_to_lower_m: -0.002666
          min_signed_distance_lower_to_upper_m: -0.001883
          raw_gap_m: 0.0005282
          plane_flatness_lower: 0.07363
          lsq_vs_mean_outward_normal_deg: 6.21
          lower_vs_upper_plane_deg: 15.22
          symmetrised_vs_raw_normal_deg: 3.973e-05
          upper_approach_rate_along_normal: 0.5078
          lower_departure_rate_along_normal: 0.8507
      band_sensitivity:
        band_1mm:
          normal_change_deg: 2.4
          centre_shift_m: 0.000365
        band_2mm:
          normal_change_deg: 1.86
          centre_shift_m: 0.000329
curve:
  definitions: 'inclination of an end plate = atan2(dz, dx) of (anterior rim - posterior rim) in the sagittal
    plane; lordosis = inclination(upper) - inclination(lower) (positive when the upper end plate is extended
    relative to the lower); kyphosis = -(that). Cervical C2-C7: C2 and C7 inferior end plates (as geometry_provenance.yaml);
    thoracic T1-T12: T1 superior and T12 inferior end plates (T4-T12 also given); lumbar L1-S1: L1 superior
    and S1 superior end plates; sacral slope = angle of the S1 end plate to the horizontal (anterior rim
    low positive)'
  this_model_myotorso_pose_deg:
    cervical_lordosis_C2inf_C7inf_deg: 22.5478
    thoracic_kyphosis_T1sup_T12inf_deg: 37.4391
    thoracic_kyphosis_T4sup_T12inf_deg: 29.2142
    lumbar_lordosis_L1sup_S1sup_deg: 44.9554
    sacral_slope_deg: 28.587
  hyoid_tlspine_pose_deg:
    cervical_lordosis_C2inf_C7inf_deg: 22.5478
    thoracic_kyphosis_T1sup_T12inf_deg: 42.3321
    thoracic_kyphosis_T4sup_T12inf_deg: 35.7015
    lumbar_lordosis_L1sup_S1sup_deg: 44.0705
    sacral_slope_deg: 21.7984
  source_stated_values: 'none: no file in reference_sources, the seed paper or literature.md states a
    lordosis / kyphosis / sacral-slope value'
  segments:
    T1-T2:
      wedge_deg: 3.16
      centre_distance_m: 0.002343
      dz_m: 0.001478
    T2-T3:
      wedge_deg: -1.534
      centre_distance_m: 0.00298
      dz_m: 0.002579
    T3-T4:
      wedge_deg: 1.378
      centre_distance_m: 0.005229
      dz_m: 0.004796
    T4-T5:
      wedge_deg: -8.391
      centre_distance_m: 0.005637
      dz_m: 0.005405
    T5-T6:
      wedge_deg: -1.228
      centre_distance_m: 0.003633
      dz_m: 0.00258
    T6-T7:
      wedge_deg: -1.306
      centre_distance_m: 0.002325
      dz_m: 0.002311
    T7-T8:
      wedge_deg: -3.967
      centre_distance_m: 0.007822
      dz_m: 0.007818
    T8-T9:
      wedge_deg: -3.016
      centre_distance_m: 0.006023
      dz_m: 0.005988
    T9-T10:
      wedge_deg: -2.491
      centre_distance_m: 0.005643
      dz_m: 0.003799
    T10-T11:
      wedge_deg: -4.736
      centre_distance_m: 0.006195
      dz_m: 0.002395
    T11-T12:
      wedge_deg: -11.2
      centre_distance_m: 0.00744
      dz_m: 0.002794
    T12-L1:
      wedge_deg: 0.06288
      centre_distance_m: 0.008927
      dz_m: 0.008179
    L1-L2:
      wedge_deg: 6.845
      centre_distance_m: 0.006992
      dz_m: 0.005491
    L2-L3:
      wedge_deg: -6.909
      centre_distance_m: 0.00688
      dz_m: 0.00418
    L3-L4:
      wedge_deg: 3.207
      centre_distance_m: 0.007086
      dz_m: 0.006841
    L4-L5:
      wedge_deg: -3.744
      centre_distance_m: 0.005356
      dz_m: 0.00534
    L5-sacrum:
      wedge_deg: 8.092
      centre_distance_m: 0.02663
      dz_m: 0.02279
      distance_to_endplate_superior_below_L5_m: 0.01343
  segments_hyoid_tlspine_pose:
    T1-T2:
      wedge_deg: 5.027
      centre_distance_m: 0.003492
      dz_m: 0.003104
    T2-T3:
      wedge_deg: -0.6703
      centre_distance_m: 0.002979
      dz_m: 0.002825
    T3-T4:
      wedge_deg: 0.2432
      centre_distance_m: 0.003137
      dz_m: 0.002626
    T4-T5:
      wedge_deg: -8.524
      centre_distance_m: 0.005689
      dz_m: 0.005156
    T5-T6:
      wedge_deg: -4.936
      centre_distance_m: 0.00329
      dz_m: 0.003242
    T6-T7:
      wedge_deg: -7.306
      centre_distance_m: 0.004549
      dz_m: 0.004363
    T7-T8:
      wedge_deg: -5.822
      centre_distance_m: 0.004959
      dz_m: 0.004933
    T8-T9:
      wedge_deg: -2.994
      centre_distance_m: 0.003684
      dz_m: 0.003315
    T9-T10:
      wedge_deg: -6.626
      centre_distance_m: 0.005592
      dz_m: 0.004774
    T10-T11:
      wedge_deg: -3.869
      centre_distance_m: 0.005145
      dz_m: 0.004472
    T11-T12:
      wedge_deg: -2.739
      centre_distance_m: 0.005219
      dz_m: 0.004705
    T12-L1:
      wedge_deg: -0.9478
      centre_distance_m: 0.006626
      dz_m: 0.00493
    L1-L2:
      wedge_deg: 1.387
      centre_distance_m: 0.003737
      dz_m: 0.003251
    L2-L3:
      wedge_deg: 0.09038
      centre_distance_m: 0.00256
      dz_m: 0.002383
    L3-L4:
      wedge_deg: 3.747
      centre_distance_m: 0.005818
      dz_m: 0.005018
    L4-L5:
      wedge_deg: 2.796
      centre_distance_m: 0.006095
      dz_m: 0.005998
    L5-sacrum:
      wedge_deg: -1.416
      centre_distance_m: 0.01925
      dz_m: 0.003639
      distance_to_endplate_superior_below_L5_m: 0.0104
  pose_difference_tlspine_minus_myotorso:
    T1:
      sagittal_rotation_deg: -4.484e-15
      centroid_shift_m:
      - 1.041e-16
      - 5.584e-18
      - -3.73e-17
    T2:
      sagittal_rotation_deg: 1.865
      centroid_shift_m:
      - -2.631e-06
      - 1.969e-08
      - -0.0009849
    T3:
      sagittal_rotation_deg: 2.73
      centroid_shift_m:
      - -0.0002522
      - 9.35e-10
      - -0.0007059
    T4:
      sagittal_rotation_deg: 1.594
      centroid_shift_m:
      - -0.0007364
      - -1.044e-08
      - 0.001269
    T5:
      sagittal_rotation_deg: 1.459
      centroid_shift_m:
      - -0.002092
      - -8.89e-09
      - 0.001516
    T6:
      sagittal_rotation_deg: -2.249
      centroid_shift_m:
      - 7.558e-05
      - -1.488e-08
      - -0.0004924
    T7:
      sagittal_rotation_deg: -8.249
      centroid_shift_m:
      - 0.003416
      - -2.249e-08
      - -0.004756
    T8:
      sagittal_rotation_deg: -10.1
      centroid_shift_m:
      - 0.007874
      - -3.285e-08
      - -0.002479
    T9:
      sagittal_rotation_deg: -10.08
      centroid_shift_m:
      - 0.0126
      - -3.804e-08
      - 0.0002336
    T10:
      sagittal_rotation_deg: -14.22
      centroid_shift_m:
      - 0.01751
      - -4.658e-08
      - -0.001811
    T11:
      sagittal_rotation_deg: -13.35
      centroid_shift_m:
      - 0.02096
      - -6.175e-08
      - -0.00281
    T12:
      sagittal_rotation_deg: -4.893
      centroid_shift_m:
      - 0.01971
      - -8.156e-08
      - -0.0008664
    L1:
      sagittal_rotation_deg: -5.904
      centroid_shift_m:
      - 0.02309
      - -1.097e-07
      - 0.002743
    L2:
      sagittal_rotation_deg: -11.36
      centroid_shift_m:
      - 0.02542
      - -1.279e-07
      - 0.00427
    L3:
      sagittal_rotation_deg: -4.363
      centroid_shift_m:
      - 0.02394
      - -1.403e-07
      - 0.008988
    L4:
      sagittal_rotation_deg: -3.822
      centroid_shift_m:
      - 0.02683
      - -1.536e-07
      - 0.01105
    L5:
      sagittal_rotation_deg: 2.719
      centroid_shift_m:
      - 0.02805
      - -1.639e-07
      - 0.01278
missing:
- 'Per-vertebra thoracic masses, CGs and inertias: in no source (T2-T12 rows are the labelled assumption).'
- What MyoTorso's 18.619 kg torso contains (arms, head-neck?) is not documented; our head and neck are
  separate bodies, so if the torso includes them they are counted twice.
- 'Rib cage, sternum, scapulae, clavicles: not separate bodies in MyoTorso / Christophy (in the rigid
  torso); here their mass is whatever the torso mass holds, spread over T2-T12; HYOID''s ribcage / scapula
  / clavicle bodies are 1 kg placeholders (not used).'
- 'Pelvis / iliacs: lumped into the MyoTorso sacrum (Christophy pelvis body 0 kg).'
- 'Thoracic motion: MyoTorso''s thorax is one rigid body (T1-T12 and T12-L1 without joints): the thoracic
  curve is its fixed visual placement of the vertebra meshes.'
- 'Scale: the source masses and inertias belong to the 0.87-scaled skeleton and are not rescaled with
  it (a geometrically similar rescaling would be mass x 1.519, inertia x 2.006; not applied, no data).'
- 'L5-S1 facets: the coarse sacrum mesh has no superior articular processes (facets.L5-S1).'
- 'Facet orientation: the 212-vertex meshes give thoracic superior facets facing posterior-medially, not
  the textbook posterolateral ~20 deg to the coronal plane (facets.textbook_comparison); the paired facet
  centres T2-T3 ... L4-L5 are 0.2-3.7 mm apart (the meshes interpenetrate at most levels); T1-T2 pairs
  landmarks.csv''s T1 rows, 14.0 mm away.'
- No joints.csv rows (lumbar source joint centres are listed under lumbar_results, thoracic levels have
  none in the source).
