id: robot_2020
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    3:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '3'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '4'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                2:
                  id: 4s2
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
                3:
                  id: '5'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
                    2:
                      id: 5s2
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
            2:
              id: 3s2
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 5s2
      type: Input
    node3:
      id: node3
      layer: input
      part_id: 4s2
      type: Input
    node4:
      id: node4
      layer: input
      part_id: 3s2
      type: Input
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node1
    src: node2
    weight: -0.03226026385349748
  - dst: node1
    src: node3
    weight: 0.17562598975504215
  - dst: node1
    src: node4
    weight: -0.7189983375530005
  params:
    node1:
      amplitude: 1
      period: 2.9931755080318503
      phase_offset: 7.833295266921588
