# Unit tests of core/: each *_test.cpp is one binary.
magcal_add_gtests_in_folder(magcal_core)
