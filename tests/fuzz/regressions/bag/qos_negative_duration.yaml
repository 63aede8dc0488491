- history: 1
  depth: 10
  lifespan:
    sec: -5
    nsec: 0
