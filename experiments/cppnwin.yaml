# Revolve2's CPPNWIN genotype: a body CPPN grows V1-style modules (core, bricks, active
# hinges) on a grid and a brain CPPN gives the CPG weights (pyrevolve.genotype.cppnwin).
# Crossover and mutation always, as in Revolve2's examples. `revolve evolve experiments/cppnwin.yaml`
name: cppnwin
seed: 1
genotype: cppnwin
genotype_config:
  max_parts: 10               # Revolve2's body limit, the core included
  num_initial_mutations: 5    # mutations that make a random CPPN (Revolve2: 5)
  multineat_params: {}        # overrides of Revolve2's multineat Parameters, e.g. MutateAddNeuronProb: 0.03
population:
  size: 20
  offspring: 10
  generations: 20
  management: steady_state
  crossover_probability: 1.0
  mutation_probability: 1.0
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 20
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
