"""Revolve's ``plasticoding.crossover`` package: `crossover.CrossoverConfig` and
`standard_crossover.standard_crossover`."""
