#ÿÿÿÿe:
  ,camtarm and the pup: 24
