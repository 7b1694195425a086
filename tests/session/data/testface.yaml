# A face parameter file with every default, so that test protocols validate
# without depending on the shipped faces.
face:
  name: testface
