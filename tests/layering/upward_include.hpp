// A fixture for the layering check (cmake/check_includes.cmake), never
// compiled: checked as a file of glint_baker (layer 2), this include of the
// probes library (layer 5) points up, and the check must fail on it.
#include "glint/probes/capture.hpp"
