name: g
blocks:
  - {name: main, trials: [slow]}
strings:
  confrim: OK
  trial_title: "Essai {trial} sur {totl}"
  pause: "Pause {now}"
