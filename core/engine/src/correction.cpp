// placeholder, being implemented
