---
# Revolve2's gecko_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:71),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 13 modules: 6 active hinges, 6 bricks.
id: gecko_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge3  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick3  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge4  # revolve2: core_v1.back.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 90
              children:
                1:  # revolve2 attachment
                  id: Brick4  # revolve2: core_v1.back.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: -90
                  children:
                    2:  # revolve2 right
                      id: Hinge6  # revolve2: core_v1.back.attachment.front.attachment.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick6  # revolve2: core_v1.back.attachment.front.attachment.right.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                    3:  # revolve2 left
                      id: Hinge5  # revolve2: core_v1.back.attachment.front.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick5  # revolve2: core_v1.back.attachment.front.attachment.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
    2:  # revolve2 right
      id: Hinge2  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 attachment
          id: Brick2  # revolve2: core_v1.right.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: 0
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.left.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: 0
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
    # 13 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('gecko'), 63]), the best of 64 seeds (SOURCES.md)
    weights: [0.468856, 0.664728, 0.579387, 0.713984, 0.926821, 0.889915, 0.185241, 0.126041, 0.741092, 0.33445, 0.889674, 0.844851, 0.585878]
