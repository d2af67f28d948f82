# Hostile input: a list instead of a mapping
- model
- start
