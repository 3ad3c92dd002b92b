# Tools that generate parts of the shader library (the LTC fit for quad lights).
