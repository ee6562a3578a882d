#include "bench/metrics/results_dir.h"
