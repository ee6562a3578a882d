#include "bench/cli/compare_command.h"
