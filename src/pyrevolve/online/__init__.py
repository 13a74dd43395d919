"""Online evolution: a population born, living, mating and dying in one running world.

`rules` holds the decisions of Revolve's online schemes (births, parents, culls, mate
choice) as small functions of plain values.
"""
