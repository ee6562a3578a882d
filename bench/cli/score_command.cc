#include "bench/cli/score_command.h"
