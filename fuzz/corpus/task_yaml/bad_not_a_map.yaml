# a list instead of a map
- task: seeding
- scene: scenes/seeding.xml
