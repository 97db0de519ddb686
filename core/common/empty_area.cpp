// Compiled into an area library that has no sources of its own yet, so the build configures.
