# No loggers (tests, quick checks).
{}
