# expect: not valid YAML
# class: yaml
study: hostile
cases:
	site: {}
