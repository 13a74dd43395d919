id: robot_1025
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: 1s0
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    1:
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    2:
      id: '2'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '3'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 270
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
    3:
      id: 1s3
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
      layer: input
      part_id: 1s3
      type: Input
    node2:
      id: node2
      layer: input
      part_id: 1s1
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '2'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 1s0
      type: Input
    node5:
      id: node5
      layer: output
      part_id: '3'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '4'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '5'
      type: Oscillator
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
  - dst: node3
    src: node1
    weight: 0.5251107808897405
  - dst: node3
    src: node2
    weight: -1
  - dst: node3
    src: node3
    weight: -0.8105848580067725
  - dst: node3
    src: node4
    weight: -0.19049372037984713
  - dst: node5
    src: node2
    weight: -1
  - dst: node6
    src: node2
    weight: -0.05970011363073868
  - dst: node7
    src: node2
    weight: -0.7410181516179761
  params:
    node3:
      amplitude: 6.231477470201371
      period: 1
      phase_offset: 1
    node5:
      amplitude: 7.653015023263779
      period: 7.423395564646662
      phase_offset: 2.511000176816539
    node6:
      amplitude: 2.5614319710737528
      period: 5.217699798220927
      phase_offset: 2.0230571924938383
    node7:
      amplitude: 4.2343531614014465
      period: 9.00723917047056
      phase_offset: 6.4863325843405715
