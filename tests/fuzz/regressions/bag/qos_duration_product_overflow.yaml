- liveliness_lease_duration:
    sec: -9223372036854775808
    nsec: 0
