vessels:
  - name: a
   system: I
