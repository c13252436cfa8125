name: first
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
---
name: second
outer: [[0, 0], [4, 0], [4, 4], [0, 4]]
