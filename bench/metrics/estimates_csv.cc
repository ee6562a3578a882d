#include "bench/metrics/estimates_csv.h"
