# --- the paper's analyses (contrib/paper_analyses.py) on synthetic data -----------------
# f_crit of Brune spectra (f_c = 2, 5, 20 Hz: within 10 %; measured 3.7, 1.7,
# 1.2 %), none for a flat spectrum; P21 of regular networks exactly (10 and
# sqrt(2) / 0.1 per 0.2 R_0 cell, clipped at the cell edges); the rose of
# traces at known angles, by type.
fracas_test(analyses/synthetic ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/synthetic_test.py)
# The case-study pipeline (contrib/case_study.py run, run again, figures) on
# a tiny study of two scenes (about 40 s on one rank): every figure as PNG,
# PDF and CSV with its columns.
fracas_test(analyses/case-study-pipeline ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/case_study_pipeline.py
  $<TARGET_FILE_DIR:fracas> output-case-study-tiny)
