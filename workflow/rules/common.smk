# Shared helpers: config validation, case lists and target lists (no logic in rules or lambdas).
from pathlib import Path
from spine_model.config import validate_workflow_config, whiplash_cases, peak_label
from spine_model.cases import SEGMENT_LOADS
from spine_model.parameters import LEVELS

# --config values arrive as text: read by the schema's types; messages name the file or option of the key
validated = validate_workflow_config(config, workflow.config_settings.configfiles, workflow.config_settings.config)
config.clear()
config.update(validated)

CALIBRATED = "results/calibration/calibrated_parameters.csv"
NODES = "results/calibration/articulation_nodes.csv"
WHIPLASH_CASES = whiplash_cases(config)
TRIANGULAR_CASES = [f"whiplash_{peak_label(p)}_none" for p in config["whiplash"]["peaks_g"]]
MUSCLE_STATES = config["whiplash"]["muscles"]
TABLE1_CASES = [f"whiplash_8.5g_{state}" for state in MUSCLE_STATES]  # the paper's Table 1: 8.5 g
MUSCLE_SENSITIVITY = ["results/summary/muscle_latency_sensitivity.csv"] if "active" in MUSCLE_STATES else []
SEGMENT_LEVEL_TAG = config["segment"]["level"].replace("-", "")
SEGMENT_CASES = [f"segment_{SEGMENT_LEVEL_TAG}_{load}" for load in SEGMENT_LOADS]
FLEXIBILITY_LEVELS = LEVELS[:-1]  # C0-C1 ... C6-C7: the levels with Panjabi 2001 data
FLEXIBILITY_CASES = [f"segment_{level.replace('-', '')}_flexibility" for level in FLEXIBILITY_LEVELS]
NBDL_SUBJECTS = sorted(set(config["nbdl"]["subjects"]) | set(config["nbdl"]["subjects_8g"]))
NBDL_SUFFIXES = ["" if m == "controlled" else "_nomuscles" for m in config["nbdl"]["muscles"]]
NBDL_CASES = [f"nbdl15g_frontal_{subject}{suffix}" for subject in config["nbdl"]["subjects"] for suffix in NBDL_SUFFIXES]
NBDL8G_CASES = [f"nbdl8g_frontal_{subject}{suffix}" for subject in config["nbdl"]["subjects_8g"] for suffix in NBDL_SUFFIXES]
LATERAL_CASES = [f"nbdl7g_lateral_{side}{suffix}" for side in config["lateral"]["sides"] for suffix in NBDL_SUFFIXES]
VERTICAL_CASES = ["vertical_compression", "vertical_tension"]
REAR_IMPACT_CASES = [f"rear_impact_whole_spine_{peak_label(p)}" + ("" if state == "none" else f"_{state}")
                     for p in config["whole_spine"]["rear_impact_peaks_g"]
                     for state in config["whole_spine"]["rear_impact_muscles"]]
WHOLE_SPINE_CASES = REAR_IMPACT_CASES + ["whole_spine_whiplash_consistency", "whole_spine_vertical_compression",
                                         "whole_spine_vertical_tension"]
REPORT_PAGES = ["report/_config.yml", "report/_toc.yml"] + sorted(str(p) for p in Path("report").glob("*.md"))
FIGURES = ["fig03_model_views", "fig07_input_pulses", "fig08_posture_8.5g", "fig09_head_kinematics_8.5g",
           "fig10_intervertebral_rotations_8.5g", "fig11_head_kinematics_6.5g", "fig12_head_kinematics_4.5g",
           "fig13_head_kinematics_2.5g", "fig14_max_rotation_C2-C3", "fig15_max_rotation_C3-C4",
           "fig16_max_rotation_C4-C5", "fig17_max_rotation_C5-C6", "fig18_max_rotation_C6-C7",
           "calibration_flexion_extension", "calibration_lateral_bending", "calibration_axial_rotation",
           "calibration_nightingale2007"]
if len(MUSCLE_STATES) > 1:
    FIGURES.append("muscles_kinematics_8.5g")
VALIDATION_FIGURES = ["fig04_nbdl15g_frontal", "fig04_nbdl15g_frontal_subjects", "fig05_nbdl7g_lateral",
                      f"fig06_segment_{SEGMENT_LEVEL_TAG}", "ligament_laws", "vertical_loading",
                      "fig03_whole_spine_views", "whole_spine_rear_impact", "whole_spine_rear_impact_postures",
                      "whole_spine_vertical_loading"]


def case_files(cases, name):
    return [f"results/cases/{case}/{name}" for case in cases]


def level_of_flexibility_case(wildcards):
    tag = wildcards.level
    return f"{tag[:2]}-{tag[2:]}"


def measured_pulse_inputs(wildcards):
    return [p["file"] for p in config["measured_pulses"] if p["name"] == wildcards.pulse]


def all_targets():
    targets = case_files(WHIPLASH_CASES, "metrics.csv") + case_files(SEGMENT_CASES, "metrics.csv")
    targets += case_files(FLEXIBILITY_CASES, "errors.csv")
    targets += case_files(NBDL_CASES + NBDL8G_CASES + LATERAL_CASES + VERTICAL_CASES + WHOLE_SPINE_CASES, "metrics.csv")
    targets += ["results/summary/validation.csv", "results/summary/calibration_errors.csv",
                "results/tables/table1_disc_forces.csv", "results/summary/sensitivity.csv"]
    targets += MUSCLE_SENSITIVITY
    targets += [f"results/figures/{name}.png" for name in FIGURES + VALIDATION_FIGURES]
    if config["report"]["build"]:
        targets.append("report/_build/html/index.html")
    return targets
