dataset: cervical posterior bony contacts (spine_model/model/data/bony_contacts.csv)
derived_by: derivation/bony_contacts.py
sources:
  hyoid_model:
    file: reference_sources/opensim_HYOID_Mortensen2018_neck/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim
    sha1: 1850e8f892aad97d2921fc5e03c59533a80311af
    commit: cadf38059367a51239e6dc28c9fbe8b8fbd5149f
    citation: Mortensen et al. 2018, HYOID OpenSim neck model (vertebra meshes, pose)
  panjabi2001:
    file: reference_data/panjabi2001_cervical_flexibility/rom_1Nm.csv
    sha1: 751d8367cf279e6ec7e4e5014fc5e4c7d0d12d4f
    citation: Panjabi et al. 2001, Spine 26(24):2692-2700 (digitised, SAFER HBM validation)
  panjabi2001_curves:
    file: reference_data/panjabi2001_cervical_flexibility/flexibility.csv
    sha1: 28a3f15a89d9f858493ab5c806bc00dfa0c76423
    use: C0-C1 / C1-C2 shares of the O-C2 extension increment
  nightingale2007:
    file: reference_data/nightingale2007_cervical_flexibility/flexibility.csv
    sha1: 6e779aca35ae38be7b5eb1111c96983a08b18f96
    citation: Nightingale et al. 2007, J Biomech 40(3):535-542 (digitised, SAFER HBM validation)
  landmarks: 'spine_model/model/data/landmarks.csv, joints.csv (derivation/geometry.py): centres of rotation'
frame: 'spine_model frame: x anterior, y left, z superior, origin at the T1 superior end-plate centre
  [m]'
method: "----------------------------------\n1. Centre of rotation c: the disc centre (spine_model.model.definition.disc_frame,\
  \ from the committed\n   landmarks.csv) at C2-C3 ... C7-T1, the articulation centre (joints.csv) at\
  \ C0-C1 and C1-C2.\n2. Candidates: the upper mesh's vertices of the posterior elements near the mid-plane\
  \ (at least\n   POSTERIOR_MARGIN behind c and within POSTERIOR_HALF_WIDTH of y = 0: laminae, spinous\
  \ processes,\n   the posterior arch of C1, the occipital squama; the articular pillars and condyles,\
  \ at |y| >= 13\n   mm, are left to the facet and articulation elements) that are not already inside\
  \ the lower mesh\n   in the reference pose (the coarse meshes overlap a little at rest; generalised\
  \ winding number\n   >= 0.5 = inside).\n3. The upper mesh is rotated rigidly about c (about the y axis,\
  \ extension = negative flexion) in\n   ANGLE_STEP steps up to MAX_ANGLE; the first step at which a candidate\
  \ enters the lower mesh is\n   the mesh contact angle. The site = the deepest entering vertex there\
  \ (exact distance to the lower\n   mesh, derivation.thoracolumbar_geometry.closest_points); its point\
  \ in the reference pose is the\n   contact point, the outward normal of the lower mesh's closest triangle\
  \ there the contact normal.\n4. Symmetry: a site within MIDLINE_HALF_WIDTH of y = 0 becomes one contact\
  \ on the mid-plane (y = 0,\n   normal projected onto the sagittal plane); a lateral site becomes a left/right\
  \ pair (mirror image).\n5. Clearance (gap): the closure of the contact under the rigid rotation, closure(theta)\
  \ =\n   -n . ((R(theta) - I)(p - c)), at the engagement angle theta_e = max(mesh contact angle, largest\n\
  \   measured extension of that level). The second term is a data constraint: the segment was\n   measured\
  \ to extend that far, so bone cannot have stopped it before; where the coarse generic\n   meshes put\
  \ the posterior elements closer than that, the data win. The largest measured\n   extension (:func:`reference_extension`)\
  \ is the Nightingale 2007 mean at -3.5 N m where the level\n   was tested to 3.5 N m (C4-C5, C6-C7);\
  \ elsewhere the level's Panjabi 2001 extension at -1 N m plus\n   the Nightingale increment from -1\
  \ to -3.5 N m of its tested neighbour (ASSUMPTION: C2-C3 and\n   C3-C4 take C4-C5's, C5-C6 the mean\
  \ of C4-C5's and C6-C7's; C0-C1 and C1-C2 their share of the\n   O-C2 increment, spine_model.calibration.cervical.upper_cervical_shares);\
  \ C7-T1 (no data) takes C6-C7's."
parameters:
  posterior_margin_m: 0.005
  posterior_half_width_m: 0.01
  angle_step_deg: 0.05
  max_angle_deg: 45.0
  midline_half_width_m: 0.003
per_level:
  C0-C1:
    centre_m:
    - 0.0137819
    - 0.0
    - 0.1244244
    mesh_contact_angle_deg: 17.45
    reference_extension_deg: 21.987570338548352
    engagement_angle_deg: 21.987570338548352
    governed_by: Panjabi 2001 extension at -1 Nm + 0.416 x the O-C2 increment from -1 to -3.5 Nm of Nightingale
      2007 (ASSUMPTION)
    site_vertex_index: 1234
    site_depth_at_contact_step_m: 3.0e-06
    candidate_vertices: 128
    upper_vertices_inside_lower_at_rest: 0
  C1-C2:
    centre_m:
    - 0.0128819
    - 0.0
    - 0.1130244
    mesh_contact_angle_deg: 18.45
    reference_extension_deg: 15.180429661451651
    engagement_angle_deg: 18.45
    governed_by: mesh contact angle
    site_vertex_index: 1
    site_depth_at_contact_step_m: 1.68e-05
    candidate_vertices: 34
    upper_vertices_inside_lower_at_rest: 19
  C2-C3:
    centre_m:
    - 0.0161907
    - 0.0
    - 0.0906076
    mesh_contact_angle_deg: 3.4000000000000004
    reference_extension_deg: 6.763
    engagement_angle_deg: 6.763
    governed_by: Panjabi 2001 extension at -1 Nm + the C4-C5 increment from -1 to -3.5 Nm of Nightingale
      2007 (ASSUMPTION)
    site_vertex_index: 72
    site_depth_at_contact_step_m: 2.64e-05
    candidate_vertices: 54
    upper_vertices_inside_lower_at_rest: 0
  C3-C4:
    centre_m:
    - 0.0161732
    - 0.0
    - 0.0729689
    mesh_contact_angle_deg: 0.2
    reference_extension_deg: 7.1690000000000005
    engagement_angle_deg: 7.1690000000000005
    governed_by: Panjabi 2001 extension at -1 Nm + the C4-C5 increment from -1 to -3.5 Nm of Nightingale
      2007 (ASSUMPTION)
    site_vertex_index: 72
    site_depth_at_contact_step_m: 1.03e-05
    candidate_vertices: 51
    upper_vertices_inside_lower_at_rest: 0
  C4-C5:
    centre_m:
    - 0.0129444
    - 0.0
    - 0.0551484
    mesh_contact_angle_deg: 1.1
    reference_extension_deg: 8.567
    engagement_angle_deg: 8.567
    governed_by: Nightingale 2007 extension at -3.5 Nm
    site_vertex_index: 73
    site_depth_at_contact_step_m: 2.12e-05
    candidate_vertices: 42
    upper_vertices_inside_lower_at_rest: 1
  C5-C6:
    centre_m:
    - 0.009503
    - 0.0
    - 0.0365305
    mesh_contact_angle_deg: 6.75
    reference_extension_deg: 8.198
    engagement_angle_deg: 8.198
    governed_by: Panjabi 2001 extension at -1 Nm + the C4-C5 / C6-C7 mean increment from -1 to -3.5 Nm
      of Nightingale 2007 (ASSUMPTION)
    site_vertex_index: 72
    site_depth_at_contact_step_m: 1.07e-05
    candidate_vertices: 41
    upper_vertices_inside_lower_at_rest: 0
  C6-C7:
    centre_m:
    - 0.0053686
    - 0.0
    - 0.0189378
    mesh_contact_angle_deg: 3.1500000000000004
    reference_extension_deg: 6.988
    engagement_angle_deg: 6.988
    governed_by: Nightingale 2007 extension at -3.5 Nm
    site_vertex_index: 57
    site_depth_at_contact_step_m: 7.0e-06
    candidate_vertices: 41
    upper_vertices_inside_lower_at_rest: 0
  C7-T1:
    centre_m:
    - 0.0011896
    - 0.0
    - 0.001641
    mesh_contact_angle_deg: 17.95
    reference_extension_deg: 6.988
    engagement_angle_deg: 17.95
    governed_by: mesh contact angle
    site_vertex_index: 23
    site_depth_at_contact_step_m: 1.61e-05
    candidate_vertices: 41
    upper_vertices_inside_lower_at_rest: 0
caveats:
- 'The HYOID meshes are coarse (142 vertices per cervical vertebra): a site is a mesh vertex and the normal
  that of one triangle, so the contact location is known to a few millimetres.'
- 'Levels whose meshes meet before the largest measured extension (C0-C1, C2-C3, C3-C4, C4-C5, C5-C6,
  C6-C7): the gap there is set by the data (engagement at the measured angle), not by the mesh.'
- 'The contact is a point on a plane fixed in the lower vertebra (like the facets): valid for the few
  millimetres of approach it is meant to stop, not for sliding across the bone.'
- 'No data in shared/ give the stiffness of bone-on-bone contact: the facet law is reused (assumption).'
