# Table of contents of the spine_model validation report (Jupyter Book 1.x, sphinx-external-toc).
format: jb-book
root: intro
parts:
  - caption: Model and validation
    chapters:
      - file: model
      - file: calibration
      - file: whiplash
      - file: findings
      - file: musculature
      - file: injury
      - file: uncertainty
  - caption: Validation against experiments
    chapters:
      - file: validation
      - file: nbdl_frontal
      - file: lateral
      - file: segment
      - file: ligaments
      - file: vertical
  - caption: Whole spine
    chapters:
      - file: whole_spine
  - caption: Appendices
    chapters:
      - file: provenance
      - file: contract
