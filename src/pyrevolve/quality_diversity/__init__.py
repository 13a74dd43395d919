"""Quality diversity on Revolve's genotypes: MAP-Elites over Revolve's morphological and brain
measures (``population.algorithm: map_elites``) and novelty search in the steady-state EA
(``population.selection: novelty``), on the same evaluators, database, resume and dashboard.

* `settings`: the experiment file's ``population.archive`` and ``population.novelty``;
* `measures`: the descriptors (Revolve's measures) read from stored individuals;
* `archive`: the elite archive (pyribs' grid or CVT archive) and its statistics;
* `emitter`: our ask/tell emitter, varying elites with the genotype's own operators;
* `novelty`, `revolve2_novelty`: k-nearest-neighbour novelty, Revolve2's morphological metric;
* `map_elites`: the MAP-Elites run, resumable exactly (the archive is replayed from the
  stored evaluations);
* `plots`: the archive heatmap and the QD-score and coverage over generations.
"""
