# simulation tests
