# (component not yet built)
