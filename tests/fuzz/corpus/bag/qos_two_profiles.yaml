- history: 1
  depth: 10
  reliability: 1
  durability: 2
  deadline:
    sec: 0
    nsec: 100000000
  lifespan:
    sec: 9223372036
    nsec: 854775807
  liveliness: 3
  liveliness_lease_duration:
    sec: 1
    nsec: 500000000
  avoid_ros_namespace_conventions: false
- history: 3
  depth: 0
  reliability: 2
  durability: 1
  deadline:
    sec: 9223372036
    nsec: 854775807
  lifespan:
    sec: 9223372036
    nsec: 854775807
  liveliness: 1
  liveliness_lease_duration:
    sec: 9223372036
    nsec: 854775807
  avoid_ros_namespace_conventions: false