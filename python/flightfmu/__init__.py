"""Python side of flightfmu: flying the FMUs in dist/ with fmpy, and drawing the results."""
