"""Sample statistics as bendrig's --summary defines them (tests' independent
reference): the mean, the SD with n - 1, and quantiles linear between order
statistics at index (n - 1) p (GSL's gsl_stats_quantile_from_sorted_data)."""
import math


def mean(x):
    return sum(x) / len(x)


def sd(x):
    m = mean(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1))


def quantile(x, p):
    x = sorted(x)
    h = (len(x) - 1) * p
    i = int(math.floor(h))
    return x[i] if i + 1 >= len(x) else x[i] + (h - i) * (x[i + 1] - x[i])
