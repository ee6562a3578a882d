#include "bench/metrics/compare.h"
