- history: 1
  depth: 10
  deadline:
    sec: 9223372035
    nsec: 9223372036854775807
