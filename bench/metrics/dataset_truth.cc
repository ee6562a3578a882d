#include "bench/metrics/dataset_truth.h"
