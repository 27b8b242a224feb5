# volume/mesh/image readers
