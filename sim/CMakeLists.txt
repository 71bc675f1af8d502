# sim/: the Simbody remote scene (see issue 3). Only targets in sim/ include Simbody headers.
