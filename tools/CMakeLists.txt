# tools_common and the executables (placeholder until tools/common lands).
