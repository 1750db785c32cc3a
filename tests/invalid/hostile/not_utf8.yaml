# expect: not a text file
# class: yaml
study: hostile
description: ÿþ
