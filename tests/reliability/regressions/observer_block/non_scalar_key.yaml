observer:
  ? [A]
  : 1
