fixed_frame_transforms:
- transform:
    rotation: [0, 0, 0, 1]
    translation: [0, 0, 0]
  child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.4234110266940888, 0.7765624417887894, -0.057739225959585236, -1.8606775200713508, -2.7570112677239824, 1.3715205868886824,
      -0.012127034238947761]
name: narrow_shelf
world:
  collision_objects:
  - id: shelf_board
    primitives:
    - type: box
      dimensions: [0.18308336880669537, 0.5857224271062865, 0.021304710714278946]
    primitive_poses:
    - position: [-0.5062432049966407, -0.2436877104673074, 0.5202859559710473]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
  - id: shelf_back
    primitives:
    - type: box
      dimensions: [0.021304710714278946, 0.5857224271062865, 0.27413511923473427]
    primitive_poses:
    - position: [-0.5863836217461376, -0.2546693841449721, 0.3725660409965407]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
  - id: shelf_table
    primitives:
    - type: box
      dimensions: [0.3294124154711562, 0.8783805204352082, 0.04611062604475444]
    primitive_poses:
    - position: [-0.4337560739960395, -0.2337547696271447, 0.21244316835679639]
      orientation: [-0.0, -0.0, -0.9976826948582924, 0.06803852129709514]
