# inspector: added with the VTK inspector issue
