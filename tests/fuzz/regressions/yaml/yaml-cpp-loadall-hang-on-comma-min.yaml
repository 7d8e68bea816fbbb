, theta)
