# --- the paper's analyses (contrib/paper_analyses.py) on synthetic data -----------------
# f_crit of Brune spectra (f_c = 2, 5, 20 Hz: within 10 %; measured 3.7, 1.7,
# 1.2 %), none for a flat spectrum; P21 of regular networks exactly (10 and
# sqrt(2) / 0.1 per 0.2 R_0 cell, clipped at the cell edges); the rose of
# traces at known angles, by type.
fracas_test(analyses/synthetic ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/synthetic_test.py)
