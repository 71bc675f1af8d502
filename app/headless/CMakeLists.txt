# app/headless (in progress)
