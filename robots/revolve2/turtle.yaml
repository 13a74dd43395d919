---
# Revolve2's turtle_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:659),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 20 modules: 13 active hinges, 6 bricks.
id: turtle_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    3:  # revolve2 left
      id: Brick1  # revolve2: core_v1.left
      type: FixedBrick
      params: {red: 0.1961, green: 0.1961, blue: 1.0}
      orientation: 0
      children:
        2:  # revolve2 right
          id: Hinge1  # revolve2: core_v1.left.right
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 0
        3:  # revolve2 left
          id: Hinge2  # revolve2: core_v1.left.left
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 90
          children:
            1:  # revolve2 attachment
              id: Hinge3  # revolve2: core_v1.left.left.attachment
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: -90
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.left.left.attachment.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Brick3  # revolve2: core_v1.left.left.attachment.attachment.front
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
                    2:  # revolve2 right
                      id: Hinge5  # revolve2: core_v1.left.left.attachment.attachment.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick4  # revolve2: core_v1.left.left.attachment.attachment.right.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Brick5  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.front
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                            2:  # revolve2 right
                              id: Hinge8  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Brick6  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                                  children:
                                    2:  # revolve2 right
                                      id: Hinge9  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment.right
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 0
                                    3:  # revolve2 left
                                      id: Hinge10  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment.left
                                      type: ActiveHinge
                                      params: {red: 1.0, green: 1.0, blue: 1.0}
                                      orientation: 90
                                      children:
                                        1:  # revolve2 attachment
                                          id: Hinge11  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment.left.attachment
                                          type: ActiveHinge
                                          params: {red: 1.0, green: 1.0, blue: 1.0}
                                          orientation: -90
                                          children:
                                            1:  # revolve2 attachment
                                              id: Hinge12  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment.left.attachment.attachment
                                              type: ActiveHinge
                                              params: {red: 1.0, green: 1.0, blue: 1.0}
                                              orientation: 0
                                              children:
                                                1:  # revolve2 attachment
                                                  id: Hinge13  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.right.attachment.left.attachment.attachment.attachment
                                                  type: ActiveHinge
                                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                                  orientation: 0
                            3:  # revolve2 left
                              id: Hinge6  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.left
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 90
                              children:
                                1:  # revolve2 attachment
                                  id: Hinge7  # revolve2: core_v1.left.left.attachment.attachment.right.attachment.left.attachment
                                  type: ActiveHinge
                                  params: {red: 1.0, green: 1.0, blue: 1.0}
                                  orientation: -90
                    3:  # revolve2 left
                      id: Hinge4  # revolve2: core_v1.left.left.attachment.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
brain:
  type: cpg
  learner:
    type: none
  controller:
    reset_neuron_random: false
    use_frame_of_reference: false
    init_neuron_state: 0.707
    range_ub: 1.0
    signal_factor_all: 4.0
    signal_factor_mid: 2.5
    signal_factor_left_right: 2.5
    abs_output_bound: 1.0
    # 28 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('turtle'), 30]), the best of 64 seeds (SOURCES.md)
    weights: [0.182423, 0.332687, 0.756488, 0.871883, 0.00907, 0.990765, 0.480084, 0.774265, 0.708008, 0.212294, 0.197174, 0.938309, 0.632757, 0.704218, 0.681304, 0.388607, 0.766258, 0.373742, 0.366492, 0.446284, 0.743501, 0.483727, 0.716206, 0.248947, 0.601323, 0.345287, 0.107501, 0.636329]
