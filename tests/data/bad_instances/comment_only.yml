# an instance will go here
