# Cross-target proofs. On the host these run the M4 and A7 sub-build artefacts
# (RVP_M4_BINARY_DIR / RVP_A7_BINARY_DIR) and compare them with the x86-64 build.
