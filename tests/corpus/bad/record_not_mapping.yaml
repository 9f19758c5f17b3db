vessels:
  - just a string
