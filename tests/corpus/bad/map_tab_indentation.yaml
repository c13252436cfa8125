name: tab
outer:
	- [0, 0]
	- [4, 0]
	- [4, 4]
