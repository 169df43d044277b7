# behaviours tests
