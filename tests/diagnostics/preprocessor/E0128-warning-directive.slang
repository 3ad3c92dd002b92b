// #warning reports its message as a warning.
#warning the fast path is disabled
