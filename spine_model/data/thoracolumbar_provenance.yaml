description: Thoracolumbar bodies (T2-T12, L1-L5, sacrum) and vertebral landmarks of spine_model in the
  model frame of spine_model/data/landmarks.csv, registered onto its T1.
generated_by: scripts/derive_thoracolumbar_geometry.py (deterministic; imports scripts/derive_geometry.py)
outputs:
- spine_model/data/thoracolumbar_bodies.csv
- spine_model/data/thoracolumbar_landmarks.csv
- spine_model/data/thoracolumbar_provenance.yaml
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
    sha1: d3e1f06e7382372151ba343475a40f26d72d086e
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
    use: our T1 (via derive_geometry.py) and a cross-check of the curve in HYOID's own pose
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
    tlspine.vtp in our frame, as in derive_geometry.py) by the least-squares similarity transform over
    the 212 vertex pairs (Umeyama); pairs from iterative closest points, checked one-to-one. p_ours =
    s R p_myotorso + t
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
  symmetry: symmetrised with derive_geometry.symmetrise (mid-sagittal points and CGs y = 0, Ixy = Iyz
    = 0); largest change 1.499 mm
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
  vertebrae: 'derive_geometry.py functions on the y = 0 section of each registered mesh: split_anterior_posterior
    (body / arch loops), vertebral_body_landmarks (diagonal rim extremes, end-plate centre = rim midpoint,
    posterior_wall_superior), posterior_arch_landmarks (lamina and spinous points)'
  sacrum: 'largest y = 0 section loop of sacrum.stl: S1 anterior-superior rim max(x+z), posterior-superior
    rim max(z-x), end-plate centre = midpoint. The coarse mesh''s top outline runs from the dorsal surface
    (no sacral canal at y = 0) to an anterior tip 2-3 cm in front of L5, so the midpoint lies anterior
    of L5; endplate_superior_below_L5 = foot of the perpendicular from L5''s endplate_inferior_centre
    on that line (for an L5-S1 disc)'
  not_derived: facets (the cervical criterion |n_z| >= 0.5 does not fit the near-vertical thoracic (coronal)
    and lumbar (sagittal) facets), sacrum inferior / posterior landmarks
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
      sagittal_rotation_deg: -2.882e-15
      centroid_shift_m:
      - 1.041e-16
      - 5.001e-18
      - -4.77e-17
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
- Facet landmarks are not derived; no joints.csv rows (lumbar source joint centres are listed under lumbar_results,
  thoracic levels have none in the source).
