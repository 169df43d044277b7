# robots tests
