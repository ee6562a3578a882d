#include "bench/metrics/results_json.h"
