description: Body inertial data, vertebral landmarks and joint centres of spine_model derived from the
  OpenSim HYOID 1.2 head-neck model (default upright pose).
generated_by: derivation/geometry.py (deterministic; rerun reproduces the files byte for byte)
outputs:
- spine_model/model/data/bodies.csv
- spine_model/model/data/landmarks.csv
- spine_model/model/data/joints.csv
- spine_model/model/data/geometry_provenance.yaml
source:
  model: HYOID 1.2 (HYOID_1.2_ScaledStrenght_UpdatedInertia.osim, OpenSim 4.0 format)
  citation: Mortensen JD, Vasavada AN, Merryweather AS (2018) PLoS ONE 13(6):e0199912; base model Vasavada
    AN, Li S, Delp SL (1998) Spine 23(4):412-422
  repository: MyoHub/myoconverter, folder models/osim/Neck6D/
  commit: cadf38059367a51239e6dc28c9fbe8b8fbd5149f
  licence: MIT (model, LICENSE_model_MIT.txt, copyright 2018); myoconverter repository Apache-2.0
  files:
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/README.md
    sha1: 3cc1c5c739fd7e623c6c8a032b0d5c94faf15680
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim
    sha1: 1850e8f892aad97d2921fc5e03c59533a80311af
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/skull.vtp
    sha1: 0dc30986a47a921952ab16703c2858e99cec7048
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv1.vtp
    sha1: a0317505f141bfbd6482a3db50da18de6d8b794c
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv2.vtp
    sha1: c12caacc808a88b8fead78a33d485c2d1681e1f3
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv3.vtp
    sha1: d03f1585348f3901859c65aeab5a0382f66c4f05
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv4.vtp
    sha1: 52c8afa5ef3cd25c24578eba538b45ff7f76501d
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv5.vtp
    sha1: dcb436b6ae8e08cd8207bad72b62ac0bf069196a
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/cerv6.vtp
    sha1: 31c531b521effefd3df665f83f10a71397853874
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/rotatedcerv7.vtp
    sha1: 19c22f865c34e4751ec9b89f7bd493e13468fb4c
  - path: reference_sources/opensim_HYOID_Mortensen2018_neck/Geometry/tlspine.vtp
    sha1: 897b06d1551986edbe9465f7eefb383c37ba055d
frames:
  opensim: x anterior, y superior, z right (ground; gravity 0 -9.80665 0)
  ours: x anterior, y left, z superior
  mapping: ours = (x_os, -z_os, y_os) (proper rotation); inertia I_ours = M I_os M^T
  origin: centre of the T1 superior end plate (midpoint of its mid-sagittal anterior and posterior rim
    points), i.e. T1 endplate_superior_centre = (0, 0, 0); axes parallel to OpenSim ground
  origin_in_opensim_ground_m:
  - -0.046475
  - 0.3604156
  - 6.776264e-21
  pose: 'HYOID default pose: CustomJoint offsets composed ground -> spine -> cerv7 ... cerv1 -> skull
    (all offset orientations are zero) with every coordinate at its default value, including the SpatialTransform
    (SimmSpline/Linear) rotations at those values'
  default_pose_effect:
    max_body_rotation_rad: 2.77e-06
    max_origin_shift_vs_zero_pose_m: 1.08e-07
  midsagittal_plane: y = 0 (OpenSim z = 0, contains all HYOID joint centres and mass centres); the cervical
    meshes are mirror-symmetric about planes within 0.2 mm of it
units_and_rounding: SI; lengths rounded to 1e-7 m, masses to 1e-9 kg, inertias to 1e-12 kg m^2
bodies:
  C0: 'HYOID skull: mass, mass_center and inertia from the .osim (jaw body: 0 kg)'
  C1-C7: HYOID cerv1..cerv7 mass and mass_center; inertia of the mesh (cerv1..cerv6.vtp, rotatedcerv7.vtp)
    as a uniform-density closed solid scaled to the HYOID mass, taken about the mesh centroid (not shifted
    to the HYOID CG; the parallel-axis term is listed below)
  T1: top connected component of tlspine.vtp (see t1_isolation); mass = volume x mean density of C3-C7
    (HYOID mass / mesh volume); CG = centroid; inertia from the mesh
  inertia_method: 'divergence theorem: signed tetrahedra (centroid ref, triangle); covariance det(A) A
    C0 A^T with C0 = [[2,1,1],[1,2,1],[1,1,2]]/120; I = tr(C) 1 - C about the centroid; polygons fan-triangulated;
    meshes checked closed and consistently oriented (every edge used once in each direction)'
t1_isolation:
  method: vertex-connected components of tlspine.vtp; T1 = component with the highest centroid (a closed
    212-vertex vertebra shell)
  n_components: 30
  component_vertices: 212
  component_sizes:
  - 26
  - 212
  - 452
  second_highest_centroid_gap_m: 0.012719430695826317
landmark_methods:
  midsagittal_section: mesh section with y = 0 chained into closed loops; for C2-T1 the anterior loop
    is the vertebral body, the posterior one the lamina + spinous process; for C1 the anterior and posterior
    arches
  body_rims: 'vertices of the body section extreme in the diagonal directions: anterior-superior max(x+z),
    anterior-inferior max(x-z), posterior-superior max(z-x), posterior-inferior max(-x-z)'
  endplate_centres: midpoint of the anterior and posterior rim points of the end plate
  C2_superior: 'no superior end plate: the C2 section runs from the anterior-inferior rim straight to
    the dens; endplate_superior_centre, body_anterior_superior and body_posterior_superior are omitted
    and dens_tip (highest section vertex) given'
  lamina: lamina_superior = anterior-superior vertex max(x+z) of the arch section; lamina_inferior = lowest
    point of the arch section on the vertical line 20 % of the arch length behind its front
  spinous: spinous_tip = most posterior vertex of the arch section; spinous_superior / _inferior = upper
    / lower border of the arch section on the perpendicular to the axis lamina midpoint -> tip at the
    axis midpoint
  facets_C2inf_C3_T1: area-weighted centroid of the surface (1 mm samples) facing up (superior facet,
    n_z >= 0.5) or down (inferior, n_z <= -0.5) and exposed (a vertical ray in that direction leaves the
    mesh) inside the articular-pillar box x in [arch front - 4 mm, posterior-inferior rim + 3 mm], |y|
    >= 10 mm
  facets_C1_C2: 'C1 inferior and C2 superior (lateral atlanto-axial joint; the meshes touch): contact
    patch = surface samples (1 mm) with |y| >= 7 mm within 1.5 mm of the minimum distance to the other
    mesh, area-weighted centroid; C1 superior: exposed up-facing surface of the lateral mass (x between
    the arches'' inner faces, 8 mm <= |y| <= 25 mm)'
  C0: occipital condyle = mean of the skull vertices within 1.5 mm of the lowest skull vertex within 8
    mm (horizontal) of the C1 superior facet centre, per side; centre = midpoint; basion / opisthion =
    anterior / posterior end of the foramen-magnum chord (the mesh closes the foramen with a lid of long
    triangles; its mid-sagittal chord is the longest segment of the skull section above the C1 ring)
  C1: anterior_arch / posterior_arch = area centroids of the arch mid-sagittal sections; posterior_tubercle
    = most posterior vertex of the posterior-arch section
  disc_height: z of the upper vertebra's endplate_inferior_centre minus z of the lower one's endplate_superior_centre
  lordosis: C2-C7 angle between the C2 and C7 inferior end-plate lines (anterior-inferior minus posterior-inferior
    rim, sagittal plane), positive when C2 is extended relative to C7
  symmetry: 'symmetrised (symmetrise): left/right pairs averaged to exact mirror images, mid-sagittal
    points, CGs and joint centres at y = 0, Ixy = Iyz = 0; largest change 66.23 mm'
joints: HYOID CustomJoint child-frame origins (aux1jnt = C0-C1 ... aux7jnt = C6-C7, auxt1jnt = C7-T1)
  in the default pose
results:
  mesh_centroid_minus_hyoid_cg_m:
    C0:
    - -0.01576
    - 2.059e-07
    - 0.01467
    C1:
    - 0.001642
    - 9.082e-09
    - 0.0008736
    C2:
    - 0.000652
    - -5.263e-05
    - 0.00188
    C3:
    - 0.001051
    - -0.0003748
    - -0.0002728
    C4:
    - 0.001391
    - -0.0002826
    - 6.221e-05
    C5:
    - -0.001253
    - -0.0002499
    - 0.002014
    C6:
    - -0.001099
    - -0.0002144
    - 0.002117
    C7:
    - -0.0002525
    - -0.0002144
    - 0.001452
  parallel_axis_term_over_mean_moment:
    C1: 0.009743
    C2: 0.0201
    C3: 0.006597
    C4: 0.009543
    C5: 0.0216
    C6: 0.02115
    C7: 0.008181
  mesh_volume_m3:
    C1: 1.257e-05
    C2: 1.28e-05
    C3: 1.291e-05
    C4: 1.389e-05
    C5: 1.645e-05
    C6: 1.68e-05
    C7: 1.68e-05
    T1: 2.397e-05
  density_kg_m3:
    C3: 32530.0
    C4: 30470.0
    C5: 26080.0
    C6: 30220.0
    C7: 34770.0
  mean_density_C3_C7_kg_m3: 30810.0
  principal_radii_of_gyration_m:
    C0:
    - 0.05906
    - 0.06943
    - 0.07251
    C1:
    - 0.01366
    - 0.01885
    - 0.02288
    C2:
    - 0.01101
    - 0.01406
    - 0.01651
    C3:
    - 0.01125
    - 0.01398
    - 0.01668
    C4:
    - 0.01205
    - 0.01392
    - 0.01718
    C5:
    - 0.01232
    - 0.01617
    - 0.01942
    C6:
    - 0.01295
    - 0.01608
    - 0.01968
    C7:
    - 0.01295
    - 0.01608
    - 0.01968
    T1:
    - 0.01447
    - 0.01513
    - 0.0183
  disc_height_m:
    C2-C3: 0.003723
    C3-C4: 0.003039
    C4-C5: 0.005562
    C5-C6: 0.004852
    C6-C7: 0.004
    C7-T1: 0.003475
  lordosis_C2_C7_deg: 22.55
  facet_pair_distance_m:
    C1-C2:
      left: 0.0001657
      right: 0.0004345
    C2-C3:
      left: 0.009277
      right: 0.008806
    C3-C4:
      left: 0.008112
      right: 0.008154
    C4-C5:
      left: 0.01206
      right: 0.01197
    C5-C6:
      left: 0.01179
      right: 0.01178
    C6-C7:
      left: 0.01067
      right: 0.01062
    C7-T1:
      left: 0.01299
      right: 0.01295
    C0-C1:
      left: 0.01325
      right: 0.01313
  C1_C2_min_gap_m:
    C1_to_C2:
      left: 2.747e-05
      right: 5.37e-05
    C2_to_C1:
      left: 2.747e-05
      right: 5.37e-05
  foramen_magnum_length_m: 0.03234
caveats:
- HYOID cervical inertias (0.02/0.08/0.02 kg m^2) are placeholders and were replaced by mesh inertias.
- HYOID vertebral masses (0.42-0.59 kg) are neck-segment masses (about 30x bone density on the bone meshes);
  the bone-shaped inertia scaled to them likely underestimates a segment's inertia.
- The jaw is 0 kg in HYOID; the head (C0) is the skull body only.
- 'Meshes are coarse (142 vertices per C2-C7 vertebra): landmarks are uncertain by about 1-3 mm. The posterior
  wall of the C3-C7 bodies runs obliquely in the mid-sagittal section, so the posterior-superior rim lies
  7-11 mm anterior of the posterior-inferior rim (superior end plates 12-13 mm deep, inferior ones 19-20
  mm; PLL segments built from these rims are inclined).'
- 'In the mid-sagittal plane the posterior arches of adjacent vertebrae overlap in height (C2-C3, C3-C4:
  the upper lamina_inferior lies about 2 mm below the lower lamina_superior), so ligamentum flavum segments
  between these points are short (4-7 mm) and far from vertical.'
- 'rotatedcerv7.vtp is cerv6.vtp rotated by about 3 deg in the sagittal plane (same volume and principal
  moments): HYOID''s C7 has C6''s shape (no long C7 spinous process).'
- 'Facet centres of adjacent vertebrae do not coincide: the meshes leave gaps at the facet joints, paired
  centres are 8-13 mm apart for C2-C3 ... C7-T1 (0.2-0.4 mm at C1-C2, where the meshes touch); the skull
  mesh is 8 mm above C1 at its closest (condyle to C1 facet 13 mm).'
- The skull mesh is not closed (6 open edges); its centroid in results is indicative only.
- T1 is not a separate HYOID body (it is part of the 70 kg spine body with placeholder inertia); its mass
  is a density-based estimate.
