# app/engine (in progress)
