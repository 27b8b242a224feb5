// golden image comparison: see golden.h
