# expect: not valid YAML: found duplicate anchor 'v'
# class: yaml
study: hostile
v1: &v {model: rigid_wheel, unsprung_mass: 400}
v2: &v {model: rigid_wheel, unsprung_mass: 9}
