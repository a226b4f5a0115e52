// `cfplan bench <name>`: the group of registered sub-benchmarks (apps/bench_<name>.cc).

#include "command_registry.h"

CFPLAN_REGISTER_COMMAND_GROUP("bench",
                              "Benchmarks (e.g. 'cfplan bench core'); see 'cfplan bench --help'")
