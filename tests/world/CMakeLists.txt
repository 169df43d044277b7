# world tests
