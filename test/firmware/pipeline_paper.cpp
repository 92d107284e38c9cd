// The pipeline firmware with the paper's model (equations (28)-(30)) in
// place of the exact levelling: same output contract as pipeline.cpp.
#define PIPELINE_MODE GcMode::Paper
#include "pipeline.cpp"
