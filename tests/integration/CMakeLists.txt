# integration tests land here
