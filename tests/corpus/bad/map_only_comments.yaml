# a map file whose author forgot everything but this comment
