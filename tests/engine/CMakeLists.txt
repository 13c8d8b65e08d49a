# Engine unit tests. Each helper-free test class covers one unit of core/engine.
