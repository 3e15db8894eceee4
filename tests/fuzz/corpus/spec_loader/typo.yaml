vehicle:
  mas: 2
